#version 450
// One model, fixed at compile time (-DOPCOUNT_MODEL=id) and optimised (glslc -O), so the SPIR-V holds exactly
// that model's instructions: the benchmark counts them.
#extension GL_GOOGLE_include_directive : require
#include "bench_models.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
#if OPCOUNT_MODEL == FCOMB_BENCH_F_PIECES || OPCOUNT_MODEL == FCOMB_BENCH_F_PIECES_INDEXED
#include "fcomb/f_pieces.glsl"
layout(std430, binding = 1) readonly buffer Lobes { FcombPieces lobes[]; };
#else
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
#endif
layout(std430, binding = 2) writeonly buffer Results { float results[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
#if OPCOUNT_MODEL == FCOMB_BENCH_F_PIECES
  results[i] = fcomb_f_pieces(cosines[i], lobes[0]);
#elif OPCOUNT_MODEL == FCOMB_BENCH_F_PIECES_INDEXED
  int k = fcomb_f_pieces_index(cosines[i], lobes[0].shape);
  results[i] = fcomb_f_pieces_at(cosines[i], lobes[0].shape, k, lobes[0].coeff[k]);
#else
  results[i] = fcomb_bench_model(OPCOUNT_MODEL, cosines[i], lobes[0]);
#endif
}
