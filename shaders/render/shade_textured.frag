// shade.frag for glTF materials with textures (host/shading/material_features.hpp): the FCOMB_FEATURES
// specialization constant says which of the five textures (set 1), the alpha mask, COLOR_0 and TANGENT this draw
// uses, so each pipeline holds only its own features' code and the host builds only the combinations a scene uses.
//   base   = baseColorFactor * baseColorTexture (sRGB, decoded by the sampler) * COLOR_0; alpha likewise;
//   MASK   : alpha < alphaCutoff is discarded;
//   n      : with a roughness texture, per pixel: r = roughnessFactor * texel.g, alpha = r^2,
//            n = clamp(2 / alpha^2 - 2, 1, 10000) (host/shading/shininess_mapping.hpp's mapping), fed to the model's
//            per-pixel form (n alone, or the minimax block from fcomb_f_comb_minimax_from_n);
//   N      : normalTexture in tangent space, scaled in xy by normalTexture.scale; the frame is TANGENT's when the
//            primitive has one, else built per pixel from the derivatives of position and uv (docs/rendering.md);
//   metallic: glTF shading: metallicFactor * metallicRoughnessTexture.b;
//   radiance = ambient term * occlusion + emissiveFactor * emissiveTexture + the lights' sum (shade.frag).
#version 450
#extension GL_GOOGLE_include_directive : require

#include "fcomb/lobe.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(constant_id = 1) const int FCOMB_FEATURES = 0;
layout(constant_id = 2) const int FCOMB_SHADING = 0;  // RENDER_SHADING_PAPER (render_layout.glsl)

#include "material_features.glsl"
#include "shade_common.glsl"

layout(set = 1, binding = 0) uniform sampler2D base_color_texture;
layout(set = 1, binding = 1) uniform sampler2D metallic_roughness_texture;
layout(set = 1, binding = 2) uniform sampler2D normal_texture;
layout(set = 1, binding = 3) uniform sampler2D emissive_texture;
layout(set = 1, binding = 4) uniform sampler2D occlusion_texture;

layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv0;
layout(location = 3) in vec2 v_uv1;
layout(location = 4) in vec4 v_color;
layout(location = 5) in vec4 v_tangent;

layout(location = 0) out vec4 out_color;

bool has(int feature) { return (FCOMB_FEATURES & feature) != 0; }

// The slot's uv: its TEXCOORD set through its KHR_texture_transform.
vec2 slot_uv(RenderUvTransform t) {
  vec3 uv = vec3(t.row0.w > 0.5 ? v_uv1 : v_uv0, 1.0);
  return vec2(dot(t.row0.xyz, uv), dot(t.row1.xyz, uv));
}

// Screen-space derivatives of both TEXCOORD sets, taken from the varyings at the top of main(). Every texture is
// sampled with explicit gradients made from these: on lavapipe (Mesa 22.3) a storage-buffer load returns 0 in a
// quad's helper lanes, so the implicit derivatives of a uv computed with the Materials buffer's transform jump at
// every triangle edge and the mip level with them (lines along the edges of every mipmapped texture; the repro,
// with no fcomb code, is tests/render/mip_repro/). The GLSL specification has helper invocations execute the same
// code, loads included, so this is the driver's fault; the gradients work on any driver.
vec2 g_dx0;
vec2 g_dy0;
vec2 g_dx1;
vec2 g_dy1;

// The slot's uv derivatives along x (columns 0) and y (1): the varying's, through the transform's linear part
// (exact: KHR_texture_transform is affine).
mat2 slot_gradients(RenderUvTransform t) {
  bool second = t.row0.w > 0.5;
  mat2 linear = mat2(t.row0.x, t.row1.x, t.row0.y, t.row1.y);
  return mat2(linear * (second ? g_dx1 : g_dx0), linear * (second ? g_dy1 : g_dy0));
}

vec4 sample_slot(sampler2D s, RenderUvTransform t) {
  mat2 g = slot_gradients(t);
  return textureGrad(s, slot_uv(t), g[0], g[1]);
}

// The normal map's frame without TANGENT, per pixel from the screen-space derivatives of position and uv (the idea
// of C. Schüler, "Normal Mapping Without Precomputed Tangents", ShaderX5, 2006): dp = P_u du + P_v dv along x and y
// solved for P_u and P_v. The solve keeps the sign of the uv Jacobian's determinant, so the frame does not depend on
// the framebuffer's y direction (Vulkan's runs down, GL's up). Bitangent: glTF's normal textures have +Y up in the
// image, where v grows downwards, so B is -P_v. Both are made orthogonal to N.
// duv: the uv's derivatives along x and y (slot_gradients).
mat3 derivative_frame(vec3 N, vec3 p, mat2 duv) {
  vec3 dp1 = dFdx(p);
  vec3 dp2 = dFdy(p);
  vec2 duv1 = duv[0];
  vec2 duv2 = duv[1];
  float det = duv1.x * duv2.y - duv2.x * duv1.y;
  float sgn = det < 0.0 ? -1.0 : 1.0;
  vec3 T = (dp1 * duv2.y - dp2 * duv1.y) * sgn;  // along P_u
  vec3 B = (dp2 * duv1.x - dp1 * duv2.x) * sgn;  // along P_v
  T -= N * dot(N, T);
  B -= N * dot(N, B);
  float t2 = dot(T, T);
  float b2 = dot(B, B);
  T = t2 > 1e-30 ? T * inversesqrt(t2) : vec3(0.0);
  B = b2 > 1e-30 ? B * inversesqrt(b2) : vec3(0.0);
  return mat3(T, -B, N);
}

void main() {
  RenderMaterial m = materials[pc.material];
  // shade.frag's measurement hook (the fragment bench's flat pass): the base colour factor only, no texture read.
  if (FCOMB_MODEL == RENDER_FLAT_FRAGMENT_ID) {
    out_color = vec4(m.base_color.rgb, 1.0);
    return;
  }
  // Every derivative comes first, in uniform control flow, before any discard; the reads then use them.
  g_dx0 = dFdx(v_uv0);
  g_dy0 = dFdy(v_uv0);
  g_dx1 = dFdx(v_uv1);
  g_dy1 = dFdy(v_uv1);
  vec4 base_texel = has(FEATURE_BASE_COLOR_TEXTURE) ? sample_slot(base_color_texture, m.uv[0]) : vec4(1.0);
  vec4 metallic_roughness_texel = has(FEATURE_ROUGHNESS_TEXTURE) || has(FEATURE_METALLIC_TEXTURE)
                                      ? sample_slot(metallic_roughness_texture, m.uv[1])
                                      : vec4(1.0);
  float roughness_texel = metallic_roughness_texel.g;
  vec3 normal_texel = has(FEATURE_NORMAL_TEXTURE) ? sample_slot(normal_texture, m.uv[2]).xyz : vec3(0.5, 0.5, 1.0);
  vec3 emissive_texel = has(FEATURE_EMISSIVE_TEXTURE) ? sample_slot(emissive_texture, m.uv[3]).rgb : vec3(1.0);
  float occlusion_texel = has(FEATURE_OCCLUSION_TEXTURE) ? sample_slot(occlusion_texture, m.uv[4]).r : 1.0;

  vec4 vertex_color = has(FEATURE_VERTEX_COLOR) ? v_color : vec4(1.0);
  vec3 base = m.base_color.rgb * base_texel.rgb * vertex_color.rgb;
  float alpha = m.factors.x * base_texel.a * vertex_color.a;

  vec3 n = v_normal;
  float n2 = dot(n, n);
  vec3 N = n2 > 1e-20 ? n * inversesqrt(n2) : normalize(cross(dFdx(v_world), dFdy(v_world)));
  // The normal map is applied in the front face's frame; a back face then takes the result negated, so a
  // double-sided sheet's back is its front turned over (a bump on the front is a dent behind), as glTF-Sample-Viewer
  // does by negating its whole frame. Flipping N alone would mirror the map's tilt through the surface instead.
  if (has(FEATURE_NORMAL_TEXTURE)) {
    vec3 t = normal_texel * 2.0 - 1.0;
    t.xy *= m.factors.z;
    mat3 frame_tbn;
    if (has(FEATURE_TANGENTS)) {
      vec3 T = v_tangent.xyz - N * dot(N, v_tangent.xyz);
      float t2 = dot(T, T);
      T = t2 > 1e-20 ? T * inversesqrt(t2) : vec3(0.0);
      frame_tbn = mat3(T, cross(N, T) * v_tangent.w, N);
    } else {
      frame_tbn = derivative_frame(N, v_world, slot_gradients(m.uv[2]));
    }
    vec3 mapped = frame_tbn * t;
    float m2 = dot(mapped, mapped);
    if (m2 > 1e-20) N = mapped * inversesqrt(m2);
  }
  if (gl_FrontFacing != (pc.facing > 0.0)) N = -N;
  vec3 V = normalize(frame.eye.xyz - v_world);

  FcombLobe lobe = m.lobe;
  float s = m.base_color.a;
  if (has(FEATURE_ROUGHNESS_TEXTURE)) {
    float r = clamp(m.factors.y * roughness_texel, 0.0, 1.0);
    float a2 = r * r * r * r;  // alpha = r^2, Beckmann alpha^2 = 2 / (n + 2)
    float pn = a2 > 2.0 / 10002.0 ? clamp(2.0 / a2 - 2.0, 1.0, 10000.0) : 10000.0;
    if (FCOMB_MODEL == FCOMB_MODEL_F_COMB_MINIMAX) {
      lobe = fcomb_f_comb_minimax_from_n(pn);
    } else {
      lobe.shape.x = pn;  // the models that take n alone (material_features.hpp)
    }
    s = m.flags.x != 0u ? (pn + 2.0) * 0.5 : 1.0;
  }

  float metallic = m.pbr.x * (has(FEATURE_METALLIC_TEXTURE) ? metallic_roughness_texel.b : 1.0);
  vec3 ambient = FCOMB_SHADING == RENDER_SHADING_GLTF ? ambient_gltf(N, V, base, metallic) : frame.ambient.rgb * base;
  vec3 color = ambient * mix(1.0, occlusion_texel, m.factors.w) + m.emissive.rgb * emissive_texel;
  color += shade_material(N, V, v_world, base, metallic, lobe, m.brdf, s);
  // KHR_materials_unlit: the base colour is the radiance.
  if (FCOMB_SHADING == RENDER_SHADING_GLTF && m.flags.z != 0u) color = base;
  // After every derivative (the frame above): MASK drops the fragment.
  if (has(FEATURE_ALPHA_MASK) && alpha < m.emissive.a) discard;
  out_color = vec4(color, 1.0);
}
