// (b) Every model renders on the test device without validation messages or non-finite pixels and draws a
// highlight close to exact Blinn-Phong's; (c) rendering is deterministic; MSAA resolves edges; the shading plan
// solves only the distinct (model, n) pairs and builds one pipeline per model.
#include <algorithm>
#include <bit>
#include <fstream>
#include <iterator>
#include <cmath>

#include "gpu/gpu_layout.hpp"
#include "image/image_output.hpp"
#include "scene/input_error.hpp"
#include "shading/shading_model.hpp"
#include "render_fixture.hpp"

namespace fcomb::render::test {
namespace {

double max_sum(const FloatImage& img) {
  double best = 0.0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    best = std::max(best, double{img.rgba[i]} + img.rgba[i + 1] + img.rgba[i + 2]);
  }
  return best;
}

class ModelsRenderTest : public RenderTest {};

// The fragment bench's flat pass (host/bench/fragment.hpp, measure_fragment_breakdown): with the model id
// gpu_layout::kFlatFragmentId every covered pixel is the material's base colour exactly, no lighting, and the
// background stays; so the host constant and shade.frag's RENDER_FLAT_FRAGMENT_ID are the same number.
TEST_F(ModelsRenderTest, FlatPassWritesTheBaseColour) {
  const Scene scene = load(standard_sphere());
  const FrameOptions options{};
  const Rendered lit = render(scene, "blinn_phong", 64, VK_SAMPLE_COUNT_1_BIT, options);
  ShadingPlan flat = lit.plan;
  for (auto& v : flat.variants) v.model.glsl_id = gpu_layout::kFlatFragmentId;
  Renderer renderer(*device_, scene, 64, 64, VK_SAMPLE_COUNT_1_BIT);
  const FloatImage img = renderer.render(lit.frame.settings, flat).image;
  const glm::vec3 base = scene.materials[0].base_color;
  std::size_t covered = 0, lit_differs = 0;
  for (uint32_t y = 0; y < 64; ++y) {
    for (uint32_t x = 0; x < 64; ++x) {
      const float* v = img.at(x, y);
      if (v[3] < 1.0f) continue;
      ++covered;
      EXPECT_EQ(v[0], base.r);
      EXPECT_EQ(v[1], base.g);
      EXPECT_EQ(v[2], base.b);
      lit_differs += std::abs(lit.image.at(x, y)[0] - v[0]) > 0.01f ? 1 : 0;
    }
  }
  EXPECT_GT(covered, 500u);
  EXPECT_GT(lit_differs, covered / 2);  // the lit render is not flat: the hook is not the normal path
}

// The fragment bench's other passes are what their names say: the scene without instances draws nothing (only the
// background), and the RGBA16F renderer renders into RGBA16F, the image pow's within one half-float ulp.
TEST_F(ModelsRenderTest, BreakdownPassesAreWhatTheyName) {
  const Scene scene = load(standard_sphere());
  const Rendered full = render(scene, "blinn_phong", 64, VK_SAMPLE_COUNT_1_BIT);
  Scene no_draws = scene;
  no_draws.instances.clear();
  const ShadingPlan none = plan_shading(no_draws, {});
  Renderer empty(*device_, no_draws, 64, 64, VK_SAMPLE_COUNT_1_BIT);
  const FloatImage cleared = empty.render(full.frame.settings, none).image;
  for (std::size_t i = 3; i < cleared.rgba.size(); i += 4) ASSERT_EQ(cleared.rgba[i], 0.0f);  // coverage 0 everywhere
  Renderer half(*device_, scene, 64, 64, VK_SAMPLE_COUNT_1_BIT, VK_FORMAT_R16G16B16A16_SFLOAT);
  EXPECT_EQ(half.targets().formats().color, VK_FORMAT_R16G16B16A16_SFLOAT);
  const FloatImage h = half.render(full.frame.settings, full.plan).image;
  double worst = 0.0;
  for (std::size_t i = 0; i < h.rgba.size(); ++i) {
    worst =
        std::max(worst, std::abs(double{h.rgba[i]} - full.image.rgba[i]) / std::max(1.0, double{full.image.rgba[i]}));
  }
  EXPECT_LE(worst, 0x1p-10);  // one half-float ulp relative (above 1) or absolute (below): the conversion may truncate
  EXPECT_GT(max_sum(h), 0.5);
  EXPECT_THROW(Renderer(*device_, scene, 8, 8, VK_SAMPLE_COUNT_1_BIT, VK_FORMAT_R8G8B8A8_UNORM), InputError);
}

TEST_F(ModelsRenderTest, EveryModelRendersCleanly) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 48;
  desc.rings = 24;
  const Scene scene = load(desc);
  const Rendered exact = render(scene, "blinn_phong", 96, VK_SAMPLE_COUNT_4_BIT);
  const double exact_peak = max_sum(exact.image);
  for (const ShadingModel& m : all_shading_models()) {
    SCOPED_TRACE(m.name);
    const Rendered r = render(scene, m.name, 96, VK_SAMPLE_COUNT_4_BIT);
    EXPECT_EQ(r.image.non_finite_count(), 0u);
    ASSERT_EQ(r.plan.pipelines.size(), 1u);
    EXPECT_EQ(r.plan.pipelines[0].name, m.name);
    // Every model puts a highlight of about the exact one's strength on the sphere (F_KUB2 alone peaks low,
    // README finding 4; Phong's R.V lobe is narrower but just as high).
    const double peak = max_sum(r.image);
    EXPECT_GT(peak, 0.6 * exact_peak);
    EXPECT_LT(peak, 1.3 * exact_peak);
  }
}

TEST_F(ModelsRenderTest, TwoRendersAreBitIdentical) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 48;
  desc.rings = 24;
  const Scene scene = load(desc);
  const Rendered a = render(scene, "f_comb", 80, VK_SAMPLE_COUNT_4_BIT);
  const Rendered b = render(scene, "f_comb", 80, VK_SAMPLE_COUNT_4_BIT);
  ASSERT_EQ(a.image.rgba.size(), b.image.rgba.size());
  EXPECT_TRUE(std::equal(a.image.rgba.begin(), a.image.rgba.end(), b.image.rgba.begin(),
                         [](float x, float y) { return std::bit_cast<uint32_t>(x) == std::bit_cast<uint32_t>(y); }));
  write_image_to(dir / "a.png", ImageFormat::png, a.image);
  write_image_to(dir / "b.png", ImageFormat::png, b.image);
  write_image_to(dir / "a.exr", ImageFormat::exr, a.image);
  write_image_to(dir / "b.exr", ImageFormat::exr, b.image);
  const auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(dir / "a.png"), bytes(dir / "b.png"));
  EXPECT_EQ(bytes(dir / "a.exr"), bytes(dir / "b.exr")) << "EXR must carry no timestamp";
}

TEST_F(ModelsRenderTest, MultisamplingSmoothsTheSilhouette) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 48;
  desc.rings = 24;
  const Scene scene = load(desc);
  const auto partial = [](const FloatImage& img) {
    std::size_t n = 0;
    for (std::size_t i = 3; i < img.rgba.size(); i += 4) n += (img.rgba[i] > 0.0f && img.rgba[i] < 1.0f) ? 1 : 0;
    return n;
  };
  EXPECT_EQ(partial(render(scene, "blinn_phong", 64, VK_SAMPLE_COUNT_1_BIT).image), 0u);
  EXPECT_GT(partial(render(scene, "blinn_phong", 64, VK_SAMPLE_COUNT_4_BIT).image), 50u);
}

TEST_F(ModelsRenderTest, PlanSolvesOnlyDistinctPairs) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 16;
  desc.rings = 8;
  desc.row_shininess = {5, 36, 80, 36};  // 36 twice: one coefficient set
  const Scene scene = load(desc);
  ShadingOptions o;
  o.default_model = *parse_shading_model("f_comb");
  const ShadingPlan plan = plan_shading(scene, o);
  ASSERT_EQ(plan.sets.size(), 3u);
  EXPECT_EQ(plan.pipelines.size(), 1u);
  EXPECT_EQ(plan.material_set[1], plan.material_set[3]);
  EXPECT_EQ(plan.gpu[2].lobe.shape[0], 80.0f);
  EXPECT_EQ(plan.shininess[0].origin, ShininessOrigin::extras);
  o.shininess = 12.0;  // --shininess overrides every material: one set
  EXPECT_EQ(plan_shading(scene, o).sets.size(), 1u);
}

TEST_F(ModelsRenderTest, MaterialsMayChooseTheirModel) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 16;
  desc.rings = 8;
  desc.row_shininess = {20, 40};
  GltfDoc doc = sphere_scene(desc);
  doc.json["materials"][0]["extras"]["fcomb"]["model"] = "f_kv";
  doc.json["materials"][1]["extras"]["fcomb"]["model"] = "schlick";
  write_gltf(dir / "mixed.gltf", doc);
  const Scene scene = load_scene(dir / "mixed.gltf");
  ShadingOptions o;
  o.default_model = *parse_shading_model("f_comb");
  const ShadingPlan plan = plan_shading(scene, o);
  ASSERT_EQ(plan.pipelines.size(), 2u);  // two models in use: two pipelines, ascending id
  EXPECT_EQ(plan.pipelines[0].name, "schlick");
  EXPECT_EQ(plan.pipelines[1].name, "f_kv");
  FrameOptions fo;
  fo.width = fo.height = 48;
  Renderer renderer(*device_, scene, 48, 48, VK_SAMPLE_COUNT_1_BIT);
  const RenderOutput out = renderer.render(prepare_frame(scene, fo).settings, plan);
  EXPECT_EQ(out.image.non_finite_count(), 0u);
  EXPECT_EQ(renderer.built_pipelines().size(), 2u);
  o.force_model = true;  // --model given: everyone uses it
  EXPECT_EQ(plan_shading(scene, o).pipelines.size(), 1u);
}

TEST_F(ModelsRenderTest, MirroredNodeShadesLikeTheOriginal) {
  // A sphere mirrored by scale (-1, 1, 1) must look like the original (normals and winding both flip back).
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 48;
  desc.rings = 24;
  const Scene plain = load(desc, "plain.gltf");
  GltfDoc doc = sphere_scene(desc);
  doc.json["nodes"][0]["scale"] = {-1.0, 1.0, 1.0};
  write_gltf(dir / "mirrored.gltf", doc);
  const Scene mirrored = load_scene(dir / "mirrored.gltf");
  const Rendered a = render(plain, "blinn_phong", 64, VK_SAMPLE_COUNT_1_BIT);
  const Rendered b = render(mirrored, "blinn_phong", 64, VK_SAMPLE_COUNT_1_BIT);
  double max_diff = 0.0;
  for (std::size_t i = 0; i < a.image.rgba.size(); ++i) {
    max_diff = std::max(max_diff, double{std::abs(a.image.rgba[i] - b.image.rgba[i])});
  }
  // The mirrored tessellation differs (the seam moves), the shading must not.
  EXPECT_LT(max_diff, 0.05);
}

}  // namespace
}  // namespace fcomb::render::test
