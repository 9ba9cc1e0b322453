// The renderer's descriptor and push-constant layout. Mirrored by host/gpu/gpu_layout.hpp (static_asserted
// offsets); vec4/mat4 members only, so std140 and std430 agree.
#ifndef FCOMB_RENDER_LAYOUT_GLSL
#define FCOMB_RENDER_LAYOUT_GLSL

#include "fcomb/lobe.glsl"

#define RENDER_MAX_LIGHTS 16
#define RENDER_LIGHT_DIRECTIONAL 0
#define RENDER_LIGHT_POINT 1
#define RENDER_LIGHT_SPOT 2
// FCOMB_MODEL's value for shade.frag's flat measurement pass (host/gpu/gpu_layout.hpp kFlatFragmentId).
#define RENDER_FLAT_FRAGMENT_ID 101
// FCOMB_SHADING's values (host/shading/shading_plan.hpp, ShadingMode).
#define RENDER_SHADING_PAPER 0
#define RENDER_SHADING_GLTF 1

struct RenderLight {
  vec4 position;   // xyz world position; w = type
  vec4 direction;  // towards the light (directional) / cone axis, travel direction (spot)
  vec4 radiance;   // rgb colour * intensity; w = range (0: unlimited)
  vec4 cone;       // spot: x = cos(outer), y = 1 / (cos(inner) - cos(outer))
};

layout(std140, set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  vec4 eye;
  vec4 ambient;
  uvec4 counts;
  RenderLight lights[RENDER_MAX_LIGHTS];
} frame;

struct RenderUvTransform {
  vec4 row0;  // w: TEXCOORD set
  vec4 row1;
};

#define RENDER_TEXTURE_SLOTS 5

struct RenderMaterial {
  vec4 base_color;  // rgb; a = specular scale
  FcombLobe lobe;
  vec4 brdf;        // the physically based models' parameters (fcomb/brdf.glsl): Cook-Torrance (alpha^2, F0, 0, 0),
                    // Löw ABC (A, B, C, F0); zero for the lobe models
  vec4 emissive;    // rgb emissiveFactor; a = alphaCutoff
  vec4 factors;     // baseColorFactor alpha, roughnessFactor, normal scale, occlusion strength
  uvec4 flags;      // x = 1: --normalize; z = 1: KHR_materials_unlit (glTF shading)
  vec4 pbr;         // glTF shading: x = metallicFactor
  RenderUvTransform uv[RENDER_TEXTURE_SLOTS];  // base colour, metallic-roughness, normal, emissive, occlusion
};

layout(std430, set = 0, binding = 1) readonly buffer Materials {
  RenderMaterial materials[];
};

struct RenderDraw {
  mat4 world;
  mat4 normal;  // columns 0..2: inverse-transpose of world's 3x3
};

layout(std430, set = 0, binding = 2) readonly buffer Draws {
  RenderDraw draws[];
};

layout(push_constant) uniform Push {
  uint draw;
  uint material;
  float facing;
  uint pad;
} pc;

#endif  // FCOMB_RENDER_LAYOUT_GLSL
