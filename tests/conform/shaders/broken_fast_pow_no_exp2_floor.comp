#version 450
// A deliberately wrong fast pow: exp2 without its floor at -127: a product below -127 shifts an exponent out of range, so tiny
// c^n come back as garbage (large or negative) values. The harness must fail it.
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
  float y = n * fcomb_fast_pow_log2(c);
  float i = floor(y);
  float f = y - i;
  float q = 1.0 + f * (fcomb_fast_pow_q1 + f * (fcomb_fast_pow_q2 + f * fcomb_fast_pow_q3));
  return intBitsToFloat(floatBitsToInt(q) + (int(i) << 23));
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  results[i] = broken_fast_pow(cosines[i % grid.cosine_count], lobes[i / grid.cosine_count].shape.x);
}
