#ifndef FCOMB_BENCH_MODELS_GLSL
#define FCOMB_BENCH_MODELS_GLSL
// Model ids the benchmark adds to the library's FCOMB_MODEL_*: the loop-overhead baseline and F_COMB's
// alternative forms. F_PIECES has its own block and kernel (throughput_pieces.comp); its ids are here so the
// benchmark's id space stays in one place.
#include "fcomb/specular.glsl"
#include "f_comb_forms.glsl"

#define FCOMB_BENCH_EMPTY 100
#define FCOMB_BENCH_F_COMB_BRANCH 101
#define FCOMB_BENCH_F_COMB_BOTH 102
#define FCOMB_BENCH_F_COMB_BOTH_U 103
#define FCOMB_BENCH_F_PIECES 110          // fcomb_f_pieces on the block copied once per invocation (selects)
#define FCOMB_BENCH_F_PIECES_INDEXED 111  // fcomb_f_pieces_at with coeff[i] loaded from the buffer (computed index)

float fcomb_bench_model(int model, float c, FcombLobe lobe) {
  switch (model) {
    case FCOMB_BENCH_EMPTY: return c;  // keeps the loop's dependency chain, costs nothing else
    case FCOMB_BENCH_F_COMB_BRANCH: return fcomb_f_comb_branch(c, lobe);
    case FCOMB_BENCH_F_COMB_BOTH: return fcomb_f_comb_both(c, lobe);
    case FCOMB_BENCH_F_COMB_BOTH_U: return fcomb_f_comb_both_u(c, lobe);
  }
  return fcomb_specular(model, c, lobe);
}

#endif  // FCOMB_BENCH_MODELS_GLSL
