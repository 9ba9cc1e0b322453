#version 450
// A deliberately wrong BRDF pair: Schlick Fresnel with exponent 4 instead of 5 in both Cook-Torrance and Low ABC.
// The harness must fail it (visible where V.H is well below 1).
#extension GL_GOOGLE_include_directive : require
#include "fcomb/brdf.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_COOK_TORRANCE;
layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Tuples { vec4 tuples[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint tuple_count; uint lobe_count; } grid;

float schlick4(float VoH, float f0) {
  float m = 1.0 - fcomb_clamp_cosine(VoH);
  float m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2);
}

float broken_brdf(float NoL, float NoV, float NoH, float VoH, vec4 p) {
  if (!(NoL > 0.0)) return 0.0;
  float nl = fcomb_brdf_cosine_floor(NoL, FCOMB_MIN_BRDF_COSINE);
  float nv = fcomb_brdf_cosine_floor(NoV, FCOMB_MIN_BRDF_COSINE);
  float g = fcomb_g_cook_torrance(NoH, nv, nl, VoH);
  if (FCOMB_MODEL == FCOMB_MODEL_LOW_ABC) return fcomb_s_abc(NoH, p.x, p.y, p.z) * schlick4(VoH, p.w) * g / (nl * nv);
  return fcomb_d_beckmann(NoH, p.x) * schlick4(VoH, p.y) * g / (4.0 * nl * nv);
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.tuple_count * grid.lobe_count) return;
  vec4 k = tuples[i % grid.tuple_count];
  results[i] = broken_brdf(k.x, k.y, k.z, k.w, lobes[i / grid.tuple_count].cubic);
}
