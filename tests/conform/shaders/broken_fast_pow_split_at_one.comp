#version 450
// A deliberately wrong fast pow: the mantissa taken from c's exponent field as it stands (m in
// [1, 2), the split at 1 instead of sqrt(1/2)): the log2 cubic is then used on x in [0, 1), outside the [-0.29, 0.41]
// it was fitted on. The harness must fail it.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/fast_pow.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_FAST_POW;
layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint cosine_count; uint lobe_count; } grid;

float broken_fast_pow(float c, float n) {
  c = fcomb_clamp_cosine(c);
  int bits = floatBitsToInt(c);
  int e = (bits >> 23) - 127;
  float x = intBitsToFloat((bits & 0x007FFFFF) | 0x3F800000) - 1.0;
  float p = fcomb_fast_pow_p0 + x * (fcomb_fast_pow_p1 + x * (fcomb_fast_pow_p2 + x * fcomb_fast_pow_p3));
  return fcomb_fast_pow_exp2(n * (float(e) + x * p));
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  results[i] = broken_fast_pow(cosines[i % grid.cosine_count], lobes[i / grid.cosine_count].shape.x);
}
