// Fragment cost per model: real renders through the project's renderer, timed by its timestamp queries, the models
// interleaved within each repetition and the ratio to pow taken within the same repetition.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench/stats.hpp"
#include "fcomb/vk/device.hpp"

namespace fcomb::bench {

struct FragmentScene {
  std::string name;            // "fullscreen" or "teapot"
  std::filesystem::path path;  // glTF file
  bool fill_frame = false;     // camera inside the sphere's silhouette: every pixel is shaded once
};

struct FragmentOptions {
  std::vector<std::string> models;  // shading-model names; must include blinn_phong (the floor is always added)
  double shininess = 80.0;
  uint32_t width = 1024, height = 1024;
  uint32_t repetitions = 9, warmup = 2;
  std::function<void(const std::string&)> progress;
};

struct FragmentResult {
  std::string scene;
  std::string model;
  uint32_t width = 0, height = 0;
  Stats gpu_ms;
  Stats ratio_to_pow;
  // (time - floor) / (pow - floor) per repetition, the floor being the same pass with no specular lobe (the
  // "no_specular" row, kNoSpecular): the lobe's own cost against pow's, net of everything else in the frame.
  Stats net_ratio_to_pow;
};

// The floor's row name: the pow plan with every pipeline's model id set to one fcomb_specular does not know (it
// returns 0 for those), so the compiler drops the lobe and the half vector and keeps the rest of the pass.
inline constexpr const char* kNoSpecular = "no_specular";

// What a fragment pass's time is made of: the same scene and size as measure_fragment's, each part timed in the same
// repetitions and divided by pow's pass (RGBA32F, 1 sample) of that repetition.
//   clear          the render pass with no draws: clear and store of the targets;
//   flat           every draw, the fragment shader writing the base colour only (kFlatFragmentId): rasterisation,
//                  the vertex stage, depth and the colour writes;
//   no_specular    the full shading without the lobe (measure_fragment's floor);
//   pow            the full shading with pow (the reference, 1.0);
//   pow_rgba16f    pow into an RGBA16F target instead of RGBA32F;
//   pow_msaa4      pow with 4 samples per pixel and the resolve (skipped where the device lacks 4x MSAA);
//   readback_copy  the copy of pow's result into the host-visible buffer (GPU timestamps after the pass);
//   host_read      the host's read of that buffer into floats (wall clock, CPU; not GPU time).
struct FragmentPart {
  std::string scene;
  std::string part;
  uint32_t width = 0, height = 0;
  Stats ms;
  Stats ratio_to_pow;
};
std::vector<FragmentPart> measure_fragment_breakdown(const vk::Device& device, const FragmentScene& scene,
                                                     const FragmentOptions& options);

// False in an executable built without the renderer (fcomb-core, fragment_unavailable.cpp): run_plan then skips
// the fragment sections and says so, and measure_fragment must not be called.
bool fragment_available();

// Throws std::invalid_argument without blinn_phong, render::InputError for a bad scene.
std::vector<FragmentResult> measure_fragment(const vk::Device& device, const FragmentScene& scene,
                                             const FragmentOptions& options);

}  // namespace fcomb::bench
