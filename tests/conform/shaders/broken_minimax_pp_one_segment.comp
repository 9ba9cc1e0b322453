#version 450
// A deliberately wrong per-pixel minimax F_COMB: the n >= 3 segment's coefficients for every n (no select), so
// the block is wrong for n < 3. The harness must fail it.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/f_comb_minimax_pp.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB_MINIMAX_PP;
layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint cosine_count; uint lobe_count; } grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  float n = clamp(lobes[i / grid.cosine_count].shape.x, 1.0, 10000.0);
  float x = 1.0 / n;
  bvec4 low = bvec4(n < 3.0);
  vec4 h = FCOMB_MMPP_H_HEAD0 + x * (FCOMB_MMPP_H_HEAD1 + x * FCOMB_MMPP_H_HEAD2);
  vec4 b = FCOMB_MMPP_H_TAIL0 + x * (FCOMB_MMPP_H_TAIL1 + x * FCOMB_MMPP_H_TAIL2);
  results[i] = fcomb_f_comb_minimax(cosines[i % grid.cosine_count], fcomb_minimax_pp_block(n, h, b));
}
