#ifndef FCOMB_BENCH_MODELS_GLSL
#define FCOMB_BENCH_MODELS_GLSL
// Model ids the benchmark adds to the library's FCOMB_MODEL_*: the loop-overhead baseline and F_COMB's
// alternative forms; the library's BRDF ids (20, 21) are benchmarked through fcomb_bench_brdf. F_PIECES has its own block and kernel (throughput_pieces.comp); its ids are here so the
// benchmark's id space stays in one place.
#include "fcomb/brdf.glsl"
#include "fcomb/specular.glsl"
#include "f_comb_forms.glsl"

#define FCOMB_BENCH_EMPTY 100
#define FCOMB_BENCH_F_COMB_BRANCH 101
#define FCOMB_BENCH_F_COMB_BOTH 102
#define FCOMB_BENCH_F_COMB_BOTH_U 103
#define FCOMB_BENCH_F_COMB_MINIMAX_PP_BOTH 104  // fcomb_f_comb_minimax_from_n_both: both segments, results selected
#define FCOMB_BENCH_F_PIECES 110          // fcomb_f_pieces on the block copied once per invocation (selects)
#define FCOMB_BENCH_F_PIECES_INDEXED 111  // fcomb_f_pieces_at with coeff[i] loaded from the buffer (computed index)

// The physically based BRDFs (library ids FCOMB_MODEL_COOK_TORRANCE, FCOMB_MODEL_LOW_ABC) take four cosines, not
// one. They are made from c and three runtime factors in lobe.epicenter.xyz (host/bench/throughput.cpp), so they
// are four distinct runtime values — nothing folds, and no clamp or product is shared between them — for three
// multiplies, which their rows include. lobe.cubic holds the BRDF's parameters (fcomb_brdf_specular_cosines).
float fcomb_bench_brdf(int model, float c, FcombLobe lobe) {
  return fcomb_brdf_specular_cosines(model, c * lobe.epicenter.x, c * lobe.epicenter.y, c, c * lobe.epicenter.z,
                                     lobe.cubic);
}

float fcomb_bench_model(int model, float c, FcombLobe lobe) {
  switch (model) {
    case FCOMB_MODEL_COOK_TORRANCE: return fcomb_bench_brdf(model, c, lobe);
    case FCOMB_MODEL_LOW_ABC: return fcomb_bench_brdf(model, c, lobe);
    case FCOMB_BENCH_EMPTY: return c;  // keeps the loop's dependency chain, costs nothing else
    case FCOMB_BENCH_F_COMB_BRANCH: return fcomb_f_comb_branch(c, lobe);
    case FCOMB_BENCH_F_COMB_BOTH: return fcomb_f_comb_both(c, lobe);
    case FCOMB_BENCH_F_COMB_BOTH_U: return fcomb_f_comb_both_u(c, lobe);
    case FCOMB_BENCH_F_COMB_MINIMAX_PP_BOTH: return fcomb_f_comb_minimax(c, fcomb_f_comb_minimax_from_n_both(lobe.shape.x));
  }
  return fcomb_specular(model, c, lobe);
}

#endif  // FCOMB_BENCH_MODELS_GLSL
