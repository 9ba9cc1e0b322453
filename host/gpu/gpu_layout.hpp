// C++ mirrors of the blocks shaders/render/{mesh.vert,shade.frag} read. Every member is a vec4, mat4 or a
// 4-component uint/int vector, so std140 (the frame UBO) and std430 (the SSBOs, push constants) agree and the
// offsets below hold for both. Keep in sync with shaders/render/render_layout.glsl.
#pragma once

#include <cstddef>
#include <cstdint>

#include "gpu/lobe_params.hpp"

namespace fcomb::render::gpu_layout {

inline constexpr uint32_t kMaxLights = 16;  // the frame UBO's fixed array; more lights are an InputError
// shade.frag's RENDER_FLAT_FRAGMENT_ID: as the model id, the fragment writes the base colour only (the fragment
// bench's flat pass; the test render.ModelsRenderTest.FlatPassWritesTheBaseColour holds the two together).
inline constexpr int kFlatFragmentId = 101;

inline constexpr uint32_t kLightDirectional = 0;
inline constexpr uint32_t kLightPoint = 1;
inline constexpr uint32_t kLightSpot = 2;

struct alignas(16) Light {
  float position[4];   // xyz world position (point, spot); w = kLight* type as float
  float direction[4];  // xyz unit: towards the light (directional), the cone axis the light travels (spot)
  float radiance[4];   // rgb = colour * intensity; w = range (0: unlimited)
  float cone[4];       // spot: x = cos(outer), y = 1 / max(cos(inner) - cos(outer), 1e-4); else unused
};
static_assert(sizeof(Light) == 64);
static_assert(offsetof(Light, direction) == 16 && offsetof(Light, radiance) == 32 && offsetof(Light, cone) == 48);

// binding 0, uniform, std140.
struct alignas(16) FrameUniforms {
  float view_proj[16];  // column-major clip-from-world, Vulkan clip space (y down, depth 0..1)
  float eye[4];         // xyz world camera position
  float ambient[4];     // rgb: constant ambient radiance, multiplied by the base colour
  uint32_t counts[4];   // x = number of lights
  Light lights[kMaxLights];
};
static_assert(offsetof(FrameUniforms, view_proj) == 0);
static_assert(offsetof(FrameUniforms, eye) == 64);
static_assert(offsetof(FrameUniforms, ambient) == 80);
static_assert(offsetof(FrameUniforms, counts) == 96);
static_assert(offsetof(FrameUniforms, lights) == 112);
static_assert(sizeof(FrameUniforms) == 112 + 64 * kMaxLights);

// A texture's uv: uv' = (dot(row0.xyz, (uv, 1)), dot(row1.xyz, (uv, 1))) (KHR_texture_transform); row0.w = which
// TEXCOORD set (0 or 1).
struct alignas(16) UvTransform {
  float row0[4];
  float row1[4];
};
static_assert(sizeof(UvTransform) == 32);

inline constexpr uint32_t kTextureSlots = 5;  // base colour, metallic-roughness, normal, emissive, occlusion

// binding 1, storage, std430: one per scene material, holding the lobe (or the BRDF parameters) of its (model, n)
// coefficient set, and what the textured shader reads (shade.frag reads base_color, lobe, brdf and emissive).
struct alignas(16) Material {
  float base_color[4];   // rgb linear base colour; a = specular scale (1, or (n+2)/2 with --normalize)
  gpu::LobeParams lobe;  // FcombLobe
  float brdf[4];         // cook_torrance: alpha^2, F0, 0, 0; low_abc: A, B, C, F0; 0 for the lobe models
  float emissive[4];     // rgb emissiveFactor; a = alphaCutoff
  float factors[4];      // baseColorFactor alpha, roughnessFactor, normalTexture.scale, occlusionTexture.strength
  uint32_t flags[4];     // x = 1: --normalize (the per-pixel specular scale is (n + 2) / 2); z = 1: unlit (gltf)
  float pbr[4];          // the glTF shading mode's: x = metallicFactor
  UvTransform uv[kTextureSlots];
};
static_assert(offsetof(Material, base_color) == 0);
static_assert(offsetof(Material, lobe) == 16);
static_assert(offsetof(Material, brdf) == 64);
static_assert(offsetof(Material, emissive) == 80);
static_assert(offsetof(Material, factors) == 96);
static_assert(offsetof(Material, flags) == 112);
static_assert(offsetof(Material, pbr) == 128);
static_assert(offsetof(Material, uv) == 144);
static_assert(sizeof(Material) == 144 + 32 * kTextureSlots);

// binding 2, storage, std430: one per draw instance.
struct alignas(16) Draw {
  float world[16];   // column-major world-from-local
  float normal[16];  // inverse-transpose of world's upper 3x3 in columns 0..2 (mat4 for alignment), normalised later
};
static_assert(offsetof(Draw, normal) == 64);
static_assert(sizeof(Draw) == 128);

// Push constants (vertex + fragment).
struct PushConstants {
  uint32_t draw = 0;      // index into Draws
  uint32_t material = 0;  // index into Materials
  float facing = 1.0f;    // -1 for mirroring transforms (negative determinant): front faces flip
  uint32_t pad = 0;
};
static_assert(sizeof(PushConstants) == 16);
static_assert(offsetof(PushConstants, material) == 4 && offsetof(PushConstants, facing) == 8);

}  // namespace fcomb::render::gpu_layout
