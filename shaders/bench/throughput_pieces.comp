#version 450
// throughput.comp for F_PIECES, which reads its own block (FcombPieces). FCOMB_BENCH_F_PIECES passes the
// material's block straight from the buffer at every evaluation, so the computed-index read of coeff[i] is part
// of the timed cost (what an engine's shader does with a per-material UBO/SSBO entry); FCOMB_BENCH_F_PIECES_LOCAL
// copies the block once per invocation first, as throughput.comp does for FcombLobe. Same bindings, push
// constants, loop and drift as throughput.comp.
#extension GL_GOOGLE_include_directive : require
#include "bench_models.glsl"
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
  return FCOMB_MODEL == FCOMB_BENCH_F_PIECES_LOCAL ? fcomb_f_pieces(c, local) : fcomb_f_pieces(c, lobes[0]);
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
  results[i] = (acc.x + acc.y) + (acc.z + acc.w);
}
