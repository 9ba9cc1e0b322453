#version 450
// The throughput kernel for the float16 path: t = 1 - c is formed in float32 and converted once per
// evaluation (what a shader that keeps N.H in float32 would do), the model runs in float16.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#include "fcomb/f16.glsl"
#include "keep_vector.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(local_size_x_id = 1) in;
layout(constant_id = 2) const int ITERATIONS = 64;

layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Params {
  uint count;
  float step;
} params;

float16_t evaluate(float16_t t, FcombLobe16 lobe) { return fcomb_specular_f16(FCOMB_MODEL, t, lobe, t); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  FcombLobe16 lobe = fcomb_lobe16(lobes[0]);
  vec4 c = cosines[i] - params.step * vec4(0.0, 0.25, 0.5, 0.75);
  f16vec4 acc = f16vec4(0.0);
  for (int k = 0; k < ITERATIONS / 4; ++k) {
    f16vec4 t = f16vec4(1.0 - c);
    acc.x += evaluate(t.x, lobe);
    acc.y += evaluate(t.y, lobe);
    acc.z += evaluate(t.z, lobe);
    acc.w += evaluate(t.w, lobe);
    c -= params.step;
  }
  results[i] = fcomb_bench_keep_vector(float((acc.x + acc.y) + (acc.z + acc.w)));
}
