// What shade.frag and shade_textured.frag share: the light arriving at a point, and the lights' diffuse + specular
// sum in either shading mode (the formulas at the top of shade.frag). The including shader declares FCOMB_MODEL and
// FCOMB_SHADING.
#ifndef FCOMB_RENDER_SHADE_COMMON_GLSL
#define FCOMB_RENDER_SHADE_COMMON_GLSL

#include "fcomb/brdf.glsl"
#include "fcomb/fcomb.glsl"
#include "fcomb/microfacet.glsl"
#include "render_layout.glsl"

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

// Sum over the frame's lights of E [base / pi max(N.L, 0) + s F / pi (N.L > 0)]; `lobe` and `s` may be per pixel.
vec3 shade_lights(vec3 N, vec3 V, vec3 p, vec3 base, FcombLobe lobe, vec4 brdf, float s) {
  vec3 color = vec3(0.0);
  for (uint i = 0u; i < frame.counts.x; ++i) {
    vec3 L;
    vec3 E;
    light_at(frame.lights[i], p, L, E);
    float NdotL = dot(N, L);
    if (NdotL > 0.0) {
      float specular;
      if (fcomb_is_brdf_model(FCOMB_MODEL)) {
        // Physically based models: the full BRDF times N.L, scaled by s (host/shading/shading_model.hpp).
        specular = fcomb_brdf_specular(FCOMB_MODEL, N, L, V, brdf) * NdotL * s;
      } else {
        float c;
        if (FCOMB_MODEL == FCOMB_MODEL_PHONG) {
          c = fcomb_phong_cosine(N, L, V);
        } else {
          vec3 h = L + V;
          float h2 = dot(h, h);
          c = h2 > 1e-20 ? dot(N, h) * inversesqrt(h2) : 0.0;  // L = -V: no half vector, no highlight
        }
        specular = fcomb_specular(FCOMB_MODEL, c, lobe) * s;
      }
      color += E * ((base * NdotL + vec3(specular)) * kInvPi);
    }
  }
  return color;
}

// The glTF metallic-roughness material with the model's lobe as D (fcomb/microfacet.glsl): the sum over the lights
// of E N.L [(1 - F) (1 - metallic) base / pi + F D V], F0 = mix(0.04, base, metallic) (glTF 2.0, Appendix B).
// n = lobe.shape.x (per pixel where the caller set it). N.V is clamped to 1e-4 so grazing and back-facing views
// (a normal map tilting N away from V) keep V finite.
vec3 shade_lights_gltf(vec3 N, vec3 V, vec3 p, vec3 base, float metallic, FcombLobe lobe) {
  vec3 f0 = mix(vec3(0.04), base, metallic);
  vec3 c_diff = base * (1.0 - metallic);
  float NdotV = clamp(dot(N, V), 1e-4, 1.0);
  vec3 color = vec3(0.0);
  for (uint i = 0u; i < frame.counts.x; ++i) {
    vec3 L;
    vec3 E;
    light_at(frame.lights[i], p, L, E);
    float NdotL = dot(N, L);
    if (NdotL > 0.0) {
      vec3 h = L + V;
      float h2 = dot(h, h);
      vec3 H = h2 > 1e-20 ? h * inversesqrt(h2) : N;  // L = -V: no half vector; N.H = 1 is then cut by N.L = 0
      vec3 F = fcomb_fresnel_schlick(f0, dot(V, H));
      float DV = fcomb_distribution(FCOMB_MODEL, dot(N, H), lobe) *
                 fcomb_visibility_beckmann(NdotL, NdotV, lobe.shape.x);
      color += E * (NdotL * ((vec3(1.0) - F) * c_diff * kInvPi + F * DV));
    }
  }
  return color;
}

// The constant ambient radiance's reflection in the glTF mode: a uniform environment of radiance A reflects
// A (c_diff + R_s), with R_s the specular's directional albedo; R_s is taken as Fresnel at N.V, which ignores the
// roughness (too bright on rough dielectrics at grazing angles). With occlusion, both terms are scaled by it.
vec3 ambient_gltf(vec3 N, vec3 V, vec3 base, float metallic) {
  vec3 f0 = mix(vec3(0.04), base, metallic);
  return frame.ambient.rgb * (base * (1.0 - metallic) + fcomb_fresnel_schlick(f0, max(dot(N, V), 0.0)));
}

// Either mode's lights, by FCOMB_SHADING (a specialization constant: each pipeline holds one).
vec3 shade_material(vec3 N, vec3 V, vec3 p, vec3 base, float metallic, FcombLobe lobe, vec4 brdf, float s) {
  if (FCOMB_SHADING == RENDER_SHADING_GLTF) return shade_lights_gltf(N, V, p, base, metallic, lobe);
  return shade_lights(N, V, p, base, lobe, brdf, s);
}

#endif  // FCOMB_RENDER_SHADE_COMMON_GLSL
