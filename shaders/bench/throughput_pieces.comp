#version 450
// throughput.comp for F_PIECES, which reads its own block (FcombPieces). FCOMB_BENCH_F_PIECES copies the block
// once per invocation, as throughput.comp does for FcombLobe, and calls fcomb_f_pieces (coefficients by selects).
// FCOMB_BENCH_F_PIECES_INDEXED loads coeff[i] from the buffer at every evaluation with the computed index
// (fcomb_f_pieces_index / fcomb_f_pieces_at), so that memory access is part of the timed cost, as in an engine's
// shader reading its per-material UBO/SSBO entry. Same bindings, push constants, loop and drift as throughput.comp.
#extension GL_GOOGLE_include_directive : require
#include "bench_models.glsl"
#include "keep_vector.glsl"
#include "fcomb/f_pieces.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_BENCH_F_PIECES;
layout(local_size_x_id = 1) in;
layout(constant_id = 2) const int ITERATIONS = 64;

layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombPieces lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Params {
  uint count;
  float step;
} params;

float model(float c, FcombPieces local) {
  if (FCOMB_MODEL == FCOMB_BENCH_F_PIECES_INDEXED) {
    int k = fcomb_f_pieces_index(c, local.shape);
    return fcomb_f_pieces_at(c, local.shape, k, lobes[0].coeff[k]);
  }
  return fcomb_f_pieces(c, local);
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  FcombPieces local = lobes[0];
  vec4 c = cosines[i] - params.step * vec4(0.0, 0.25, 0.5, 0.75);
  vec4 acc = vec4(0.0);
  for (int k = 0; k < ITERATIONS / 4; ++k) {
    acc.x += model(c.x, local);
    acc.y += model(c.y, local);
    acc.z += model(c.z, local);
    acc.w += model(c.w, local);
    c -= params.step;
  }
  results[i] = fcomb_bench_keep_vector((acc.x + acc.y) + (acc.z + acc.w));
}
