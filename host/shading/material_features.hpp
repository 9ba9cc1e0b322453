// The shader features one draw needs (the FCOMB_FEATURES specialization constant of shade_textured.frag, bits
// mirrored in shaders/render/material_features.glsl), the culling it needs, and which specular models take a per-pixel
// shininess. Pipelines are built only for the (model, features, culling) combinations a scene's draws use.
#pragma once

#include <cstdint>
#include <string>

#include "scene/scene.hpp"
#include "shading/shading_model.hpp"

namespace fcomb::render {

namespace feature {
inline constexpr uint32_t kBaseColorTexture = 1u << 0;
inline constexpr uint32_t kRoughnessTexture = 1u << 1;  // per-pixel n from metallicRoughnessTexture.g
inline constexpr uint32_t kNormalTexture = 1u << 2;
inline constexpr uint32_t kEmissiveTexture = 1u << 3;
inline constexpr uint32_t kOcclusionTexture = 1u << 4;
inline constexpr uint32_t kAlphaMask = 1u << 5;
inline constexpr uint32_t kVertexColor = 1u << 6;
inline constexpr uint32_t kTangents = 1u << 7;         // normal map frame from TANGENT (else from derivatives)
inline constexpr uint32_t kMetallicTexture = 1u << 8;  // glTF shading: metalness from metallicRoughnessTexture.b
inline constexpr uint32_t kAll = (1u << 9) - 1;
}  // namespace feature

// "base_color_texture+alpha_mask", or "none".
std::string feature_names(uint32_t features);

// Models whose lobe the shader can evaluate from an n computed per pixel: those that take n alone (blinn_phong,
// phong, schlick, spherical_gaussian, f_kv, f_comb_fit, f_comb_minimax_pp) and f_comb_minimax, whose block the
// shader derives from n by fcomb_f_comb_minimax_from_n. The others (f_kub, f_kub2, f_comb and the BRDFs) take
// host-solved parameters per material.
bool has_per_pixel_shininess(const ShadingModel& model);

// The features of one draw: the material's (per_pixel_n: whether its roughness texture drives n; metallic: whether
// its metallic-roughness texture's B channel is read, the glTF shading mode) and the primitive's attributes (vertex
// colours; tangents when a normal texture uses them).
uint32_t draw_features(const Material& material, bool per_pixel_n, bool metallic, const MeshPrimitive& primitive);

// back_mirrored: the back faces of a mirrored instance (negative determinant), whose winding is clockwise.
enum class Culling : uint32_t { none = 0, back = 1, back_mirrored = 2 };
Culling draw_culling(const Material& material, bool mirrored);
const char* to_string(Culling c);

}  // namespace fcomb::render
