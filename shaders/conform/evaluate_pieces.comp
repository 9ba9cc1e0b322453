#version 450
// Conformance kernel for F_PIECES, which reads its own block (FcombPieces): results[l * cosine_count + i] =
// fcomb_f_pieces(cosines[i], lobes[l]). Same bindings and push constants as evaluate.comp, so the harness runs
// it on the same code path; constant_id 0 (the model) is not used here.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/f_pieces.glsl"

layout(local_size_x_id = 1) in;

layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombPieces lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid {
  uint cosine_count;
  uint lobe_count;
} grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  uint ci = i % grid.cosine_count, li = i / grid.cosine_count;
  results[i] = fcomb_f_pieces(cosines[ci], lobes[li]);
}
