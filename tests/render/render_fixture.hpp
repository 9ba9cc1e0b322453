// Shared by the renderer tests: the validated lavapipe device of tests/lavapipe_fixture.hpp, a scratch folder per
// test, one-call rendering of a scene file, and where a render's highlight is.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "lavapipe_fixture.hpp"
#include "render/frame_setup.hpp"
#include "render/renderer.hpp"
#include "scene/scene_loader.hpp"
#include "shading/shading_plan.hpp"
#include "test_scenes.hpp"

namespace fcomb::render::test {

class RenderTest : public fcomb::test::LavapipeTest {
 protected:
  void SetUp() override {
    LavapipeTest::SetUp();
    if (IsSkipped()) return;  // no device: LavapipeTest said why
    dir = std::filesystem::temp_directory_path() /
          ("fcomb_render_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override {
    LavapipeTest::TearDown();
    if (dir.empty()) return;  // skipped before the folder was made
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }

  // Writes the scene, loads it back through the real loader.
  Scene load(const SphereSceneDesc& desc, const char* name = "scene.gltf") {
    write_gltf(dir / name, sphere_scene(desc));
    return load_scene(dir / name);
  }

  struct Rendered {
    FloatImage image;
    PreparedFrame frame;
    ShadingPlan plan;
  };
  Rendered render(const Scene& scene, const std::string& model, uint32_t size, VkSampleCountFlagBits samples,
                  FrameOptions options = {}, ShadingMode mode = ShadingMode::paper) {
    options.width = size;
    options.height = size;
    ShadingOptions shading;
    shading.shading = mode;
    shading.default_model = *parse_shading_model(model);
    shading.force_model = true;
    Rendered r{{}, prepare_frame(scene, options), plan_shading(scene, shading)};
    Renderer renderer(*device_, scene, size, size, samples);
    r.image = renderer.render(r.frame.settings, r.plan).image;
    return r;
  }

  std::filesystem::path dir;
};

// The brightest pixel (sum of RGB): where a render puts its highlight.
struct Peak {
  uint32_t x = 0, y = 0;
  double value = -1.0;
};
inline Peak brightest(const FloatImage& img) {
  Peak p;
  for (uint32_t y = 0; y < img.height; ++y) {
    for (uint32_t x = 0; x < img.width; ++x) {
      const float* v = img.at(x, y);
      const double sum = double{v[0]} + v[1] + v[2];
      if (sum > p.value) p = {x, y, sum};
    }
  }
  return p;
}
inline double distance(const Peak& a, const Peak& b) {
  return std::hypot(static_cast<double>(a.x) - b.x, static_cast<double>(a.y) - b.y);
}

}  // namespace fcomb::render::test
