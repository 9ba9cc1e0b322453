#include "shading/material_features.hpp"

#include <bit>
#include <iterator>

#include "gpu/lobe_params.hpp"

namespace fcomb::render {

std::string feature_names(uint32_t f) {
  static constexpr const char* kNames[] = {"base_color_texture", "roughness_texture", "normal_texture",
                                           "emissive_texture",   "occlusion_texture", "alpha_mask",
                                           "vertex_color",       "tangents",          "metallic_texture"};
  static_assert(std::size(kNames) == std::bit_width(feature::kAll));
  std::string out;
  for (uint32_t bit = 0; bit < std::size(kNames); ++bit) {
    if (f & (1u << bit)) out += (out.empty() ? "" : "+") + std::string(kNames[bit]);
  }
  return out.empty() ? "none" : out;
}

bool has_per_pixel_shininess(const ShadingModel& model) {
  if (model.is_brdf()) return false;
  if (model.fit_in_shader) return true;
  switch (model.reference) {
    case Model::blinn_phong:
    case Model::phong:
    case Model::schlick:
    case Model::spherical_gaussian:
    case Model::f_kv:
    case Model::fast_pow:
    case Model::f_comb_minimax: return true;
    case Model::f_kub:
    case Model::f_kub2:
    case Model::f_comb: return false;  // their blocks come from the host per material
  }
  return false;  // unreachable: no default, so -Werror=switch makes every new Model choose
}

uint32_t draw_features(const Material& m, bool per_pixel_n, bool metallic, const MeshPrimitive& p) {
  uint32_t f = 0;
  if (m.metallic_roughness_texture && metallic) f |= feature::kMetallicTexture;
  if (m.base_color_texture) f |= feature::kBaseColorTexture;
  if (m.metallic_roughness_texture && per_pixel_n) f |= feature::kRoughnessTexture;
  if (m.normal_texture) f |= feature::kNormalTexture;
  if (m.emissive_texture) f |= feature::kEmissiveTexture;
  if (m.occlusion_texture) f |= feature::kOcclusionTexture;
  if (m.alpha_mode == AlphaMode::mask) f |= feature::kAlphaMask;
  if (!p.colors.empty()) f |= feature::kVertexColor;
  if (m.normal_texture && !p.tangents.empty()) f |= feature::kTangents;
  return f;
}

Culling draw_culling(const Material& m, bool mirrored) {
  if (m.double_sided) return Culling::none;
  return mirrored ? Culling::back_mirrored : Culling::back;
}

const char* to_string(Culling c) {
  switch (c) {
    case Culling::none: return "none";
    case Culling::back: return "back";
    case Culling::back_mirrored: return "back_mirrored";
  }
  return "?";
}

}  // namespace fcomb::render
