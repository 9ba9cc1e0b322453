#version 450
// Conformance kernel for F_PIECES, which reads its own block (FcombPieces): results[l * cosine_count + i] =
// F_PIECES(cosines[i], lobes[l]). Same bindings and push constants as evaluate.comp, so the harness runs it on the
// same code path. constant_id 0 picks the entry point: 0 fcomb_f_pieces (block by value), 1 fcomb_f_pieces_index
// + fcomb_f_pieces_at with coeff[i] loaded from the buffer.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/f_pieces.glsl"

layout(constant_id = 0) const int FCOMB_PIECES_PATH = 0;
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
  float c = cosines[ci];
  if (FCOMB_PIECES_PATH == 1) {
    int k = fcomb_f_pieces_index(c, lobes[li].shape);
    results[i] = fcomb_f_pieces_at(c, lobes[li].shape, k, lobes[li].coeff[k]);
  } else {
    results[i] = fcomb_f_pieces(c, lobes[li]);
  }
}
