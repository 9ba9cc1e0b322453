// Lambert diffuse plus one fcomb specular model, chosen by the FCOMB_MODEL specialization constant: one pipeline per
// model, so the switch in fcomb_specular folds to that model's code. FCOMB_SHADING picks how the terms combine: the
// paper's (below) or the glTF metallic-roughness material (shade_common.glsl, shade_lights_gltf). Materials without textures (and draws without
// vertex colours or alpha masks) use this shader; the others shade_textured.frag. The lobe's coefficients come from the
// Materials SSBO (host-computed per (model, n)); nothing is solved per pixel.
//   radiance = ambient * base + emissive + sum_lights E * [ base / pi * max(N.L, 0) + s * F(c) / pi * (N.L > 0) ]
// with E = light colour * intensity (attenuated for point and spot lights), c = N.H (Blinn family) or R.V (phong),
// s = 1 (white, unnormalised) or (n + 2) / 2 with --normalize (making s / pi the (n + 2) / (2 pi) factor). The /pi
// on both terms reads glTF light intensities as physical illuminance, so a light of intensity pi gives a white
// Lambert surface facing it radiance 1 and an unnormalised highlight peak of 1.
// The physically based models (FCOMB_MODEL_COOK_TORRANCE, FCOMB_MODEL_LOW_ABC; fcomb/brdf.glsl) replace F(c) by
// f(L, V) (N.L), the BRDF times the cosine, with s chosen on the host so that at the mirror configuration
// L = V = N the term equals the Blinn-Phong one it is compared with: 1 unnormalised, (n + 2) / 2 c^n's peak
// normalised (host/shading/shading_model.hpp, specular_scale).
#version 450
#extension GL_GOOGLE_include_directive : require

#include "fcomb/lobe.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(constant_id = 2) const int FCOMB_SHADING = 0;  // RENDER_SHADING_PAPER (render_layout.glsl)

#include "shade_common.glsl"

layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;

layout(location = 0) out vec4 out_color;

void main() {
  // Measurement hook, not a model: the fragment bench's "flat" pass (host/bench/fragment.cpp) writes the base colour
  // and nothing else, so rasterisation, the vertex stage and the target's writes are timed without the shading. The
  // specialization constant removes this branch from every real model's pipeline.
  if (FCOMB_MODEL == RENDER_FLAT_FRAGMENT_ID) {
    out_color = vec4(materials[pc.material].base_color.rgb, 1.0);
    return;
  }
  // Interpolated normals can cancel to zero between opposing vertex normals; fall back to the face normal.
  vec3 n = v_normal;
  float n2 = dot(n, n);
  vec3 N = n2 > 1e-20 ? n * inversesqrt(n2) : normalize(cross(dFdx(v_world), dFdy(v_world)));
  // Back faces (drawn for double-sided materials) shade with the flipped normal. `facing` undoes the winding flip
  // of mirroring transforms.
  if (gl_FrontFacing != (pc.facing > 0.0)) N = -N;
  vec3 V = normalize(frame.eye.xyz - v_world);

  RenderMaterial m = materials[pc.material];
  vec3 base = m.base_color.rgb;
  vec3 ambient = FCOMB_SHADING == RENDER_SHADING_GLTF ? ambient_gltf(N, V, base, m.pbr.x) : frame.ambient.rgb * base;
  vec3 color = ambient + m.emissive.rgb;
  color += shade_material(N, V, v_world, base, m.pbr.x, m.lobe, m.brdf, m.base_color.a);
  // KHR_materials_unlit: the base colour is the radiance.
  if (FCOMB_SHADING == RENDER_SHADING_GLTF && m.flags.z != 0u) color = base;
  out_color = vec4(color, 1.0);
}
