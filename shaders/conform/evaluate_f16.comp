#version 450
// Conformance kernel for the float16 path: inputs are t = 1 - c (float32 in the buffer, converted here), results
// are widened to float32 for readback.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#include "fcomb/f16.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(local_size_x_id = 1) in;

layout(std430, binding = 0) readonly buffer Ts { float ts[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid {
  uint cosine_count;
  uint lobe_count;
} grid;

float16_t evaluate(float16_t t, FcombLobe16 lobe) { return fcomb_specular_f16(FCOMB_MODEL, t, lobe, float16_t(0.0)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  uint ci = i % grid.cosine_count, li = i / grid.cosine_count;
  results[i] = float(evaluate(float16_t(ts[ci]), fcomb_lobe16(lobes[li])));
}
