#version 450
// ALU-bound throughput kernel: each invocation evaluates the model ITERATIONS times (a multiple of 4) on cosines
// that drift by a runtime step (so nothing folds), accumulates, and writes one result.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "bench_models.glsl"
#include "keep_vector.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(local_size_x_id = 1) in;
layout(constant_id = 2) const int ITERATIONS = 64;

layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Params {
  uint count;
  float step;  // cosine drift per iteration; small enough to stay in the lobe
} params;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  FcombLobe lobe = lobes[0];
  // Four independent chains per iteration: the loop's own cost (counter, branch) is shared by four
  // evaluations and the ALUs see independent work, as in a real shader with several lights or pixels in flight.
  vec4 c = cosines[i] - params.step * vec4(0.0, 0.25, 0.5, 0.75);
  vec4 acc = vec4(0.0);
  [[unroll]] for (int k = 0; k < ITERATIONS / 4; ++k) {
    acc.x += fcomb_bench_model(FCOMB_MODEL, c.x, lobe);
    acc.y += fcomb_bench_model(FCOMB_MODEL, c.y, lobe);
    acc.z += fcomb_bench_model(FCOMB_MODEL, c.z, lobe);
    acc.w += fcomb_bench_model(FCOMB_MODEL, c.w, lobe);
    c -= params.step;
  }
  results[i] = fcomb_bench_keep_vector((acc.x + acc.y) + (acc.z + acc.w));
}
