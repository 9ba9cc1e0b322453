// Lambert diffuse plus one fcomb specular model, chosen by the FCOMB_MODEL specialization constant: one pipeline per
// model, so the switch in fcomb_specular folds to that model's code. The lobe's coefficients come from the
// Materials SSBO (host-computed per (model, n)); nothing is solved per pixel.
//   radiance = ambient * base + sum_lights E * [ base / pi * max(N.L, 0) + s * F(c) / pi * (N.L > 0) ]
// with E = light colour * intensity (attenuated for point and spot lights), c = N.H (Blinn family) or R.V (phong),
// s = 1 (white, unnormalised) or (n + 2) / 2 with --normalize (making s / pi the (n + 2) / (2 pi) factor). The /pi
// on both terms reads glTF light intensities as physical illuminance, so a light of intensity pi gives a white
// Lambert surface facing it radiance 1 and an unnormalised highlight peak of 1.
// The physically based models (FCOMB_MODEL_COOK_TORRANCE, FCOMB_MODEL_LOW_ABC; fcomb/brdf.glsl) replace F(c) by
// f(L, V) (N.L), the BRDF times the cosine, with s chosen on the host so that at the mirror configuration
// L = V = N the term equals the Blinn-Phong one it is compared with: 1 unnormalised, (n + 2) / 2 c^n's peak
// normalised (host/render/shading_model.hpp, specular_scale).
#version 450
#extension GL_GOOGLE_include_directive : require

#include "fcomb/brdf.glsl"
#include "fcomb/fcomb.glsl"
#include "render_layout.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;

layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;

layout(location = 0) out vec4 out_color;

const float kInvPi = 0.31830988618379067;

// Unit vector towards the light and the radiance arriving from it at `p`.
void light_at(RenderLight l, vec3 p, out vec3 L, out vec3 E) {
  int type = int(l.position.w);
  E = l.radiance.rgb;
  if (type == RENDER_LIGHT_DIRECTIONAL) {
    L = l.direction.xyz;
    return;
  }
  vec3 to_light = l.position.xyz - p;
  float d2 = max(dot(to_light, to_light), 1e-12);
  L = to_light * inversesqrt(d2);
  float attenuation = 1.0 / d2;
  float range = l.radiance.w;
  if (range > 0.0) {
    // KHR_lights_punctual's recommended window: reaches 0 at `range`.
    float r = d2 / (range * range);
    attenuation *= clamp(1.0 - r * r, 0.0, 1.0);
  }
  if (type == RENDER_LIGHT_SPOT) {
    float cd = dot(l.direction.xyz, -L);
    float t = clamp((cd - l.cone.x) * l.cone.y, 0.0, 1.0);
    attenuation *= t * t;
  }
  E *= attenuation;
}

void main() {
  // Interpolated normals can cancel to zero between opposing vertex normals; fall back to the face normal.
  vec3 n = v_normal;
  float n2 = dot(n, n);
  vec3 N = n2 > 1e-20 ? n * inversesqrt(n2) : normalize(cross(dFdx(v_world), dFdy(v_world)));
  // Culling is off so double-sided materials work; back faces shade with the flipped normal. `facing` undoes the
  // winding flip of mirroring transforms.
  if (gl_FrontFacing != (pc.facing > 0.0)) N = -N;
  vec3 V = normalize(frame.eye.xyz - v_world);

  RenderMaterial m = materials[pc.material];
  vec3 base = m.base_color.rgb;
  vec3 color = frame.ambient.rgb * base;
  for (uint i = 0u; i < frame.counts.x; ++i) {
    vec3 L;
    vec3 E;
    light_at(frame.lights[i], v_world, L, E);
    float NdotL = dot(N, L);
    if (NdotL > 0.0) {
      float specular;
      if (fcomb_is_brdf_model(FCOMB_MODEL)) {
        // Physically based models: the full BRDF times N.L, scaled by s (host/render/shading_model.hpp).
        specular = fcomb_brdf_specular(FCOMB_MODEL, N, L, V, m.brdf) * NdotL * m.base_color.a;
      } else {
        float c;
        if (FCOMB_MODEL == FCOMB_MODEL_PHONG) {
          c = fcomb_phong_cosine(N, L, V);
        } else {
          vec3 h = L + V;
          float h2 = dot(h, h);
          c = h2 > 1e-20 ? dot(N, h) * inversesqrt(h2) : 0.0;  // L = -V: no half vector, no highlight
        }
        specular = fcomb_specular(FCOMB_MODEL, c, m.lobe) * m.base_color.a;
      }
      color += E * ((base * NdotL + vec3(specular)) * kInvPi);
    }
  }
  out_color = vec4(color, 1.0);
}
