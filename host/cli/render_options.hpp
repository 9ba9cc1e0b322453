// The command-line options `fcomb render` and `fcomb compare` share, registered on a CLI11 subcommand and turned
// into typed renderer options (vectors "x,y,z", optional values by presence).
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "models/coeff_source.hpp"
#include "render/frame_setup.hpp"
#include "image/tone_mapping.hpp"
#include "shading/shading_plan.hpp"

namespace fcomb::render {

struct CommonCliOptions {
  std::string scene;
  std::string device;
  std::string json_path;
  std::string source = "exact";
  std::string light_dir;
  std::string camera_eye;
  std::string camera_target;
  uint32_t width = 1024;
  uint32_t height = 768;
  uint32_t samples = 0;
  double shininess = 0.0;
  double light_intensity = 0.0;
  double fov = 0.0;
  double ambient = kDefaultAmbient;
  double exposure = 0.0;
  std::string tonemap = to_string(kDefaultToneMap);
  std::string shading = "gltf";
  std::string per_pixel_fallback = "f_comb_minimax";
  std::string default_lights;  // empty: rig with --shading gltf, key with paper
  std::string view = "auto";
  bool normalize = false;
  bool validation = false;
  bool verbose = false;
  // Presence of the optional ones.
  CLI::Option* samples_opt = nullptr;
  CLI::Option* shininess_opt = nullptr;
  CLI::Option* light_intensity_opt = nullptr;
  CLI::Option* fov_opt = nullptr;
  CLI::Option* ambient_opt = nullptr;
};

void add_common_options(CLI::App& sub, CommonCliOptions& o);

// Throws InputError for malformed vectors, a bad --shading or --default-lights; fcomb::DomainError for an unknown
// --source. The glTF shading mode's defaults: the light rig and an ambient of kGltfDefaultAmbient.
FrameOptions frame_options(const CommonCliOptions& o);
// A constant environment that stands in for a viewer's image-based light (--shading gltf, no --ambient).
inline constexpr double kGltfDefaultAmbient = 0.25;
CoeffSource coeff_source(const CommonCliOptions& o);
std::optional<uint32_t> requested_samples(const CommonCliOptions& o);
std::optional<double> shininess_override(const CommonCliOptions& o);
// --shading gltf|paper; InputError naming the option otherwise.
ShadingMode shading_mode(const CommonCliOptions& o);
// --per-pixel-fallback MODEL|factor|refuse into `shading`; InputError naming the option for anything else or a model
// without a per-pixel form.
void apply_per_pixel_rule(const CommonCliOptions& o, ShadingOptions& shading);
// --exposure (finite, within +-kMaxExposureStops) and --tonemap; InputError naming the option otherwise.
DisplayTransform display_transform(const CommonCliOptions& o);

// "x,y,z" with three finite numbers; InputError naming `option` otherwise.
glm::dvec3 parse_vec3(const std::string& text, const char* option);

}  // namespace fcomb::render
