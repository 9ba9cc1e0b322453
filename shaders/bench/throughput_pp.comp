#version 450
// Per-pixel throughput kernel (issue 13): what an engine pays per pixel with LIGHTS lights. Each invocation runs
// ITERATIONS / 4 iterations of four independent pixels; each pixel has its own n (drifting by a runtime step, so
// nothing is hoisted out of the loop), computes its block from n once (the per-pixel models; per-material models
// read the host's block, as an engine's uniform), then evaluates LIGHTS lobes at LIGHTS different cosines.
// pow and the fast pow take n per pixel for free. Ratios are taken against pow with the same LIGHTS in the same run.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "bench_models.glsl"
#include "keep_vector.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB_MINIMAX_PP;
layout(local_size_x_id = 1) in;
layout(constant_id = 2) const int ITERATIONS = 64;
layout(constant_id = 3) const int LIGHTS = 1;  // 1 or 4

layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Params {
  uint count;
  float step;    // cosine drift per iteration
  float n_step;  // shininess drift per iteration (relative to the block's n)
} params;

// One pixel's lobe from n: the per-pixel models compute it, the others take the material's block.
FcombLobe pixel_lobe(float n, FcombLobe material) {
  if (FCOMB_MODEL == FCOMB_MODEL_F_COMB_MINIMAX_PP) return fcomb_f_comb_minimax_from_n(n);
  if (FCOMB_MODEL == FCOMB_BENCH_F_COMB_MINIMAX_PP_BOTH) return fcomb_f_comb_minimax_from_n_both(n);
  if (FCOMB_MODEL == FCOMB_BENCH_F_COMB_MINIMAX_PP_ONE_SEGMENT) return fcomb_bench_minimax_pp_one_segment(n);
  FcombLobe l = material;
  l.shape.x = n;  // pow (and the in-shader paper fits) read n from here
  return l;
}

float light(float c, FcombLobe lobe) {
  if (FCOMB_MODEL == FCOMB_MODEL_F_COMB_MINIMAX_PP || FCOMB_MODEL == FCOMB_BENCH_F_COMB_MINIMAX_PP_BOTH ||
      FCOMB_MODEL == FCOMB_BENCH_F_COMB_MINIMAX_PP_ONE_SEGMENT) {
    return fcomb_f_comb_minimax(c, lobe);
  }
  if (FCOMB_MODEL == FCOMB_MODEL_F_COMB || FCOMB_MODEL == FCOMB_MODEL_F_COMB_MINIMAX) {
    return fcomb_f_comb(c, lobe);  // the material's block; its n (shape.x) is the drifted one, as u needs
  }
  return fcomb_bench_model(FCOMB_MODEL, c, lobe);
}

float shade(vec4 c, FcombLobe lobe, int p) {
  if (LIGHTS == 1) return light(c[p], lobe);
  return (light(c.x, lobe) + light(c.y, lobe)) + (light(c.z, lobe) + light(c.w, lobe));
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  FcombLobe material = lobes[0];
  vec4 c = cosines[i] - params.step * vec4(0.0, 0.25, 0.5, 0.75);
  vec4 n = material.shape.x * (vec4(1.0) + params.n_step * vec4(0.0, 0.25, 0.5, 0.75));
  vec4 acc = vec4(0.0);
  // Kept a loop, on purpose (throughput.comp unrolls): a fragment shader has one pixel per lane, and unrolled, the
  // 64 pixels' blocks would all be live at once, a register pressure no fragment shader has (a one-off run, not
  // committed, had the per-pixel minimax slower unrolled than as a loop).
  [[dont_unroll]] for (int k = 0; k < ITERATIONS / 4; ++k) {
    acc.x += shade(c, pixel_lobe(n.x, material), 0);
    acc.y += shade(c, pixel_lobe(n.y, material), 1);
    acc.z += shade(c, pixel_lobe(n.z, material), 2);
    acc.w += shade(c, pixel_lobe(n.w, material), 3);
    c -= params.step;
    n += params.n_step * material.shape.x;
  }
  results[i] = fcomb_bench_keep_vector((acc.x + acc.y) + (acc.z + acc.w));
}
