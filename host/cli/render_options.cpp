#include "cli/render_options.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "models/domain.hpp"
#include "scene/input_error.hpp"

namespace fcomb::render {

ShadingMode shading_mode(const CommonCliOptions& o) {
  const auto mode = parse_shading_mode(o.shading);
  if (!mode) throw InputError(fmt::format("--shading must be gltf or paper, not '{}'", o.shading));
  if (*mode == ShadingMode::gltf && o.normalize) {
    throw InputError("--normalize is for --shading paper (the gltf mode's lobe is always the normalised D)");
  }
  return *mode;
}

void apply_per_pixel_rule(const CommonCliOptions& o, ShadingOptions& shading) {
  using Rule = ShadingOptions::PerPixelRule;
  if (o.per_pixel_fallback == "factor") {
    shading.per_pixel_rule = Rule::factor;
  } else if (o.per_pixel_fallback == "refuse") {
    shading.per_pixel_rule = Rule::refuse;
  } else {
    const auto model = parse_shading_model(o.per_pixel_fallback);
    if (!model || !has_per_pixel_shininess(*model)) {
      throw InputError(
          fmt::format("--per-pixel-fallback must be factor, refuse or a model with a per-pixel form, not "
                      "'{}'",
                      o.per_pixel_fallback));
    }
    shading.per_pixel_rule = Rule::fallback;
    shading.per_pixel_fallback = *model;
  }
}

void add_common_options(CLI::App& sub, CommonCliOptions& o) {
  sub.add_option("scene", o.scene, "glTF 2.0 scene (.gltf or .glb)")->required();
  sub.add_option("--width", o.width, "image width in pixels (default 1024, at most 16384)");
  sub.add_option("--height", o.height, "image height in pixels (default 768, at most 16384)");
  o.samples_opt = sub.add_option("--samples", o.samples,
                                 "MSAA samples; must be supported by the device (default 4 if it is, else 1)");
  sub.add_option("--source", o.source, "coefficient source: exact (default), paper_closed_form, paper_fit");
  o.shininess_opt = sub.add_option("--shininess", o.shininess,
                                   "Blinn-Phong exponent n for every material, overriding the file (1..10000)");
  sub.add_option("--shading", o.shading,
                 "gltf (default): the glTF metallic-roughness material with the model's lobe as its normalised "
                 "distribution D; paper: Lambert plus the lobe added unweighted, as the paper's Fig. 8");
  sub.add_option("--per-pixel-fallback", o.per_pixel_fallback,
                 "a material whose roughness texture drives n per pixel, under a model without a per-pixel form: "
                 "shade it with this model (default f_comb_minimax), 'factor' (the model at roughnessFactor's n, "
                 "the texture ignored) or 'refuse'");
  sub.add_flag("--normalize", o.normalize,
               "--shading paper: multiply the specular lobe by (n+2)/(2 pi) (default: unnormalised)");
  sub.add_option("--light-dir", o.light_dir,
                 "x,y,z: one white directional light shining FROM this world direction, replacing the file's");
  o.light_intensity_opt =
      sub.add_option("--light-intensity", o.light_intensity,
                     "intensity of the --light-dir or default light (default pi); scales the file's lights otherwise");
  o.ambient_opt = sub.add_option("--ambient", o.ambient,
                                 "constant ambient radiance (default 0.25 with --shading gltf, 0.03 with paper)");
  sub.add_option("--default-lights", o.default_lights,
                 "lights for a scene without its own: rig (key, fill, back; default with --shading gltf) or key "
                 "(one key light; default with paper)");
  sub.add_option("--exposure", o.exposure,
                 "exposure in stops: PNG and on-screen radiance times 2^EV before the tone map (default 0, "
                 "within +-20; EXR and metrics stay linear)");
  sub.add_option("--tonemap", o.tonemap,
                 "tone map for PNG and the screen: pbr-neutral (Khronos PBR Neutral, default) or none (clip at 1)");
  sub.add_option("--view", o.view,
                 "auto (default: the file's camera, else facing the bounds' largest face, else three-quarter), "
                 "front, back, left, right, top or three-quarter: a fixed view of the bounds, replacing the file's "
                 "camera");
  sub.add_option("--camera-eye", o.camera_eye, "x,y,z: camera position, replacing the file's camera and --view");
  sub.add_option("--camera-target", o.camera_target, "x,y,z: point looked at (default: the scene's centre)");
  o.fov_opt = sub.add_option("--fov", o.fov, "vertical field of view in degrees (default: the file's, else 45)");
  sub.add_option("--device", o.device, "device: name substring, driver (llvmpipe, radv, ...), type or #index");
  sub.add_flag("--validation", o.validation, "enable the Vulkan validation layers; any message fails the run");
  sub.add_option("--json", o.json_path, "write what was rendered (scene, size, models, pipelines, timings) as JSON");
  sub.add_flag("--verbose", o.verbose, "print the pipelines and (model, n) coefficient sets built");
}

glm::dvec3 parse_vec3(const std::string& text, const char* option) {
  glm::dvec3 v(0.0);
  std::istringstream in(text);
  std::string part;
  int count = 0;
  while (std::getline(in, part, ',')) {
    if (count == 3) throw InputError(fmt::format("{} takes x,y,z, not '{}'", option, text));
    try {
      std::size_t used = 0;
      v[count] = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(v[count])) throw std::invalid_argument("bad");
    } catch (const std::exception&) {
      throw InputError(fmt::format("{} takes three finite numbers x,y,z, not '{}'", option, text));
    }
    ++count;
  }
  if (count != 3) throw InputError(fmt::format("{} takes x,y,z, not '{}'", option, text));
  return v;
}

FrameOptions frame_options(const CommonCliOptions& o) {
  FrameOptions f;
  f.width = o.width;
  f.height = o.height;
  if (!o.camera_eye.empty()) f.camera.eye = parse_vec3(o.camera_eye, "--camera-eye");
  f.camera.view = parse_view_preset(o.view);
  if (!f.camera.view) {
    throw InputError(
        fmt::format("--view must be auto, front, back, left, right, top or three-quarter, not '{}'", o.view));
  }
  if (!o.camera_target.empty()) f.camera.target = parse_vec3(o.camera_target, "--camera-target");
  if (o.fov_opt->count() > 0) f.camera.yfov_degrees = o.fov;
  if (!o.light_dir.empty()) f.light.direction = parse_vec3(o.light_dir, "--light-dir");
  if (o.light_intensity_opt->count() > 0) f.light.intensity = o.light_intensity;
  const bool gltf = shading_mode(o) == ShadingMode::gltf;
  const std::string lights = o.default_lights.empty() ? (gltf ? "rig" : "key") : o.default_lights;
  if (lights != "rig" && lights != "key") {
    throw InputError(fmt::format("--default-lights must be rig or key, not '{}'", o.default_lights));
  }
  f.light.defaults = lights == "rig" ? DefaultLights::rig : DefaultLights::key;
  f.ambient = o.ambient_opt->count() > 0 || !gltf ? o.ambient : kGltfDefaultAmbient;
  return f;
}

CoeffSource coeff_source(const CommonCliOptions& o) {
  const auto s = parse_coeff_source(o.source);
  if (!s) throw DomainError("--source must be exact, paper_closed_form or paper_fit, not '" + o.source + "'");
  return *s;
}

std::optional<uint32_t> requested_samples(const CommonCliOptions& o) {
  if (o.samples_opt->count() == 0) return std::nullopt;
  return o.samples;
}

std::optional<double> shininess_override(const CommonCliOptions& o) {
  if (o.shininess_opt->count() == 0) return std::nullopt;
  return o.shininess;
}

DisplayTransform display_transform(const CommonCliOptions& o) {
  DisplayTransform t;
  if (!(std::isfinite(o.exposure) && std::abs(o.exposure) <= kMaxExposureStops)) {
    throw InputError(fmt::format("--exposure must be a number of stops in [{0:g}, {1:g}], not {2}", -kMaxExposureStops,
                                 kMaxExposureStops, o.exposure));
  }
  t.exposure_ev = o.exposure;
  const auto tone_map = parse_tone_map(o.tonemap);
  if (!tone_map) throw InputError(fmt::format("--tonemap must be one of {}, not '{}'", tone_map_names(), o.tonemap));
  t.tone_map = *tone_map;
  return t;
}

}  // namespace fcomb::render
