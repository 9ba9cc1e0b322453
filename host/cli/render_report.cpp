#include "cli/render_report.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "fcomb/vk/physical_device.hpp"

namespace fcomb::render {
namespace {

nlohmann::json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

const char* light_type(LightType t) {
  switch (t) {
    case LightType::directional: return "directional";
    case LightType::point: return "point";
    case LightType::spot: return "spot";
  }
  return "?";
}

}  // namespace

nlohmann::json scene_json(const Scene& scene) {
  std::size_t triangles = 0;
  std::size_t generated = 0;
  for (const MeshPrimitive& p : scene.primitives) {
    triangles += p.indices.size() / 3;
    generated += p.generated_normals ? 1 : 0;
  }
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedPrimitive& p : scene.skipped_primitives) {
    skipped.push_back({{"mesh", p.mesh}, {"primitive", p.primitive}, {"mode", p.mode}, {"reason", p.reason}});
  }
  std::size_t drawn = 0;
  for (const DrawInstance& d : scene.instances) drawn += scene.primitives[d.primitive].indices.size() / 3;
  return {{"name", scene.name},
          {"primitives", scene.primitives.size()},
          {"primitives_with_generated_normals", generated},
          {"instances", scene.instances.size()},
          {"triangles_unique", triangles},
          {"triangles_drawn", drawn},
          {"materials", scene.materials.size()},
          {"textures", scene.textures.size()},
          {"images", scene.images.size()},
          {"images_16_bit", std::count_if(scene.images.begin(), scene.images.end(),
                                          [](const TextureImage& i) { return !i.rgba16.empty(); })},
          {"samplers", scene.samplers.size()},
          {"bounds", {{"min", vec3(scene.bounds.min)}, {"max", vec3(scene.bounds.max)}}},
          {"skipped_primitives", skipped},
          {"ignored_extensions", scene.ignored_extensions},
          {"warnings", scene.warnings}};
}

nlohmann::json frame_json(const PreparedFrame& f, uint32_t width, uint32_t height, VkSampleCountFlagBits samples) {
  const View& v = f.settings.view;
  nlohmann::json lights = nlohmann::json::array();
  for (const Light& l : f.lights.lights) {
    nlohmann::json j = {
        {"name", l.name}, {"type", light_type(l.type)}, {"color", vec3(l.color)}, {"intensity", l.intensity}};
    if (l.type != LightType::point) j["direction"] = vec3(l.direction);
    if (l.type != LightType::directional) j["position"] = vec3(l.position);
    if (l.range > 0.0) j["range"] = l.range;
    lights.push_back(j);
  }
  return {{"width", width},
          {"height", height},
          {"samples", static_cast<uint32_t>(samples)},
          {"color_pipeline",
           "RGBA32F linear render target; PNG: exposure and tone map (see display), clamp to [0,1], sRGB-encode "
           "on the host, 8 bit; EXR: 32-bit float linear radiance, no exposure or tone map"},
          {"camera",
           {{"origin", v.origin},
            {"eye", vec3(v.eye)},
            {"forward", vec3(v.forward)},
            {"up", vec3(v.up)},
            {"yfov_degrees", glm::degrees(v.yfov)},
            {"znear", v.znear},
            {"zfar", v.zfar}}},
          {"lights", {{"origin", f.lights.origin}, {"list", lights}}},
          {"ambient", f.settings.ambient.r}};
}

nlohmann::json plan_json(const Scene& scene, const ShadingPlan& plan) {
  nlohmann::json pipelines = nlohmann::json::array();
  for (const ShadingModel& m : plan.pipelines) pipelines.push_back({{"model", m.name}, {"fcomb_model_id", m.glsl_id}});
  nlohmann::json sets = nlohmann::json::array();
  for (const CoefficientSet& s : plan.sets) {
    const auto& p = s.params;
    sets.push_back({{"model", s.model.name},
                    {"n", s.n},
                    {"source", to_string(s.source)},
                    {"cubic", {p.cubic[0], p.cubic[1], p.cubic[2], p.cubic[3]}},
                    {"u_tail", p.shape[1]},
                    {"u_connect", p.shape[2]}});
  }
  nlohmann::json materials = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const CoefficientSet& s = plan.sets[plan.material_set[i]];
    materials.push_back(
        {{"name", scene.materials[i].name},
         {"model", s.model.name},
         {"n", plan.shininess[i].n},
         {"n_from", to_string(plan.shininess[i].origin)},
         {"base_color",
          {scene.materials[i].base_color.r, scene.materials[i].base_color.g, scene.materials[i].base_color.b}}});
  }
  nlohmann::json variants = nlohmann::json::array();
  for (const DrawVariant& v : plan.variants) {
    variants.push_back({{"model", v.model.name},
                        {"features", feature_names(v.features)},
                        {"fcomb_features", v.features},
                        {"culling", to_string(v.culling)},
                        {"shader", v.features == 0 ? "shade.frag" : "shade_textured.frag"}});
  }
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    nlohmann::json tex = nlohmann::json::array();
    if (m.base_color_texture) tex.push_back("baseColor");
    if (m.metallic_roughness_texture) tex.push_back("metallicRoughness");
    if (m.normal_texture) tex.push_back("normal");
    if (m.emissive_texture) tex.push_back("emissive");
    if (m.occlusion_texture) tex.push_back("occlusion");
    materials[i]["textures"] = tex;
    materials[i]["n_per_pixel"] = static_cast<bool>(plan.per_pixel_n[i]);
    materials[i]["alpha_mode"] = m.alpha_mode == AlphaMode::mask    ? "MASK"
                                 : m.alpha_mode == AlphaMode::blend ? "BLEND (drawn opaque)"
                                                                    : "OPAQUE";
    materials[i]["double_sided"] = m.double_sided;
    materials[i]["metallic"] = m.metallic;
    materials[i]["unlit"] = m.unlit;
    if (!plan.model_replaced[i].empty()) materials[i]["model_replaced"] = plan.model_replaced[i];
  }
  return {{"mode", to_string(plan.shading)}, {"pipelines", pipelines}, {"variants", variants},
          {"coefficient_sets", sets},        {"materials", materials}, {"warnings", plan.warnings}};
}

nlohmann::json device_json(const vk::Device& device) {
  const auto& i = device.info();
  return {{"name", i.name},
          {"driver", vk::driver_id_name(i.driver_id)},
          {"driver_info", i.driver_info},
          {"api_version", vk::version_string(device.api_version())}};
}

nlohmann::json display_json(const DisplayTransform& t) {
  return {{"exposure_ev", t.exposure_ev}, {"exposure_scale", t.scale()}, {"tonemap", to_string(t.tone_map)}};
}

nlohmann::json display_json(const DisplayTransform& t, const DisplayImage& image) {
  nlohmann::json j = display_json(t);
  j["clipped_pixels"] = image.clipped;
  j["clipped_fraction"] = image.clipped_fraction();
  j["exposed_over_1_fraction"] = image.exposed_over_1_fraction();
  return j;
}

std::string describe_plan(const Scene& scene, const ShadingPlan& plan) {
  std::string out;
  for (const ShadingModel& m : plan.pipelines) {
    out += fmt::format("pipeline: {} (FCOMB_MODEL = {})\n", m.name, m.glsl_id);
  }
  for (const DrawVariant& v : plan.variants) {
    out += fmt::format("variant: {} features {} ({}), culling {}\n", v.model.name, feature_names(v.features),
                       v.features == 0 ? "shade.frag, no texture set" : "shade_textured.frag", to_string(v.culling));
  }
  for (const CoefficientSet& s : plan.sets) {
    const auto& p = s.params;
    out += fmt::format(
        "coefficients: {} n = {} ({}): b = [{:.6g}, {:.6g}, {:.6g}, {:.6g}], u_tail = {:.6g}, "
        "u_connect = {:.6g}\n",
        s.model.name, s.n, to_string(s.source), p.cubic[0], p.cubic[1], p.cubic[2], p.cubic[3], p.shape[1], p.shape[2]);
  }
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    out += fmt::format("material '{}': {} n = {} (from {}{})\n", scene.materials[i].name,
                       plan.sets[plan.material_set[i]].model.name, plan.shininess[i].n,
                       to_string(plan.shininess[i].origin),
                       plan.per_pixel_n[i] ? "; per pixel from metallicRoughnessTexture" : "");
  }
  return out;
}

}  // namespace fcomb::render
