#version 450
// A deliberately wrong Cook-Torrance: no N.L <= 0 cut, so light below the horizon (N.L floored to
// FCOMB_MIN_BRDF_COSINE) still reflects. The harness must fail it.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/brdf.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_COOK_TORRANCE;
layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Tuples { vec4 tuples[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint tuple_count; uint lobe_count; } grid;

float broken_brdf(float NoL, float NoV, float NoH, float VoH, vec4 p) {
  float nl = fcomb_brdf_cosine_floor(NoL, FCOMB_MIN_BRDF_COSINE);
  float nv = fcomb_brdf_cosine_floor(NoV, FCOMB_MIN_BRDF_COSINE);
  float g = fcomb_g_cook_torrance(NoH, nv, nl, VoH);
  return fcomb_d_beckmann(NoH, p.x) * fcomb_f_schlick(VoH, p.y) * g / (4.0 * nl * nv);
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.tuple_count * grid.lobe_count) return;
  vec4 k = tuples[i % grid.tuple_count];
  results[i] = broken_brdf(k.x, k.y, k.z, k.w, lobes[i / grid.tuple_count].cubic);
}
