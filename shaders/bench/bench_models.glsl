#ifndef FCOMB_BENCH_MODELS_GLSL
#define FCOMB_BENCH_MODELS_GLSL
// Model ids the benchmark adds to the library's FCOMB_MODEL_*: the loop-overhead baseline and F_COMB's
// alternative forms; the library's BRDF ids (20, 21) are benchmarked through fcomb_bench_brdf. F_PIECES has its own block and kernel (throughput_pieces.comp); its ids are here so the
// benchmark's id space stays in one place.
#include "fcomb/brdf.glsl"
#include "fcomb/specular.glsl"
#include "f_comb_forms.glsl"
#include "schlick_forms.glsl"
#include "fast_pow_forms.glsl"
#include "lobe_forms.glsl"

#define FCOMB_BENCH_EMPTY 100
#define FCOMB_BENCH_F_COMB_BRANCH 101
#define FCOMB_BENCH_F_COMB_BOTH 102
#define FCOMB_BENCH_F_COMB_BOTH_U 103
#define FCOMB_BENCH_F_COMB_MINIMAX_PP_BOTH 104  // fcomb_f_comb_minimax_from_n_both: both segments, results selected
#define FCOMB_BENCH_SCHLICK_PRINTED 105  // c / (n - n c + c), as printed (schlick_forms.glsl)
#define FCOMB_BENCH_SCHLICK_N_FORM 106   // c / (n + c (1 - n))
#define FCOMB_BENCH_SCHLICK_FMA 107      // c / fma(n, 1 - c, c)
#define FCOMB_BENCH_SCHLICK_RCP 108      // c * (1 / (n (1 - c) + c))
#define FCOMB_BENCH_SCHLICK_SWAPPED 109  // c / (c + n (1 - c))
#define FCOMB_BENCH_SCHLICK_T_CLAMPED 120  // t = sat(1 - c), (1 - t) / (n t + 1 - t)
#define FCOMB_BENCH_SCHLICK_UNCLAMPED 121  // a probe: the library's arithmetic without the clamp
#define FCOMB_BENCH_SCHLICK_U_FORM 122    // c / (n (1 - c) + c): the library's form before issue 14
#define FCOMB_BENCH_F_COMB_T 123          // u = n max(1 - c, 0): the clamp on t, before the multiply
#define FCOMB_BENCH_F_COMB_SELECT 124     // the two-cubic select: the library's form before issue 14
#define FCOMB_BENCH_F_COMB_CQ_BOTH 125    // c q(u) with both quotients evaluated, the result selected
#define FCOMB_BENCH_F_COMB_MINIMAX_SELECT 127  // the two-cubic select over the whole block: before issue 14
#define FCOMB_BENCH_F_COMB_MINIMAX_BOTH 126  // the minimax F_COMB's two polynomials evaluated, the value selected
#define FCOMB_BENCH_FAST_POW_BUILTIN_EXP2 128  // a probe: the fast pow's log2, the builtin exp2
#define FCOMB_BENCH_FAST_POW_BUILTIN_LOG2 129  // a probe: the builtin log2, the fast pow's exp2
#define FCOMB_BENCH_F_KUB_T 130                // F_KUB in t with n folded into the coefficients (lobe_forms.glsl)
#define FCOMB_BENCH_F_KV_FOLDED 131            // F_KV as c (1 - 0.786 n t), the product folded
#define FCOMB_BENCH_SPHERICAL_GAUSSIAN_EXP2 132  // exp2(-n log2(e) t), the scale folded
#define FCOMB_BENCH_F_COMB_T_FOLDED 133        // F_COMB's c q(u) in t, n folded into q's coefficients
#define FCOMB_BENCH_F_COMB_MINIMAX_PP_ONE_SEGMENT 134  // a probe: the per-pixel block from the n >= 3 segment alone
#define FCOMB_BENCH_F_KUB2_T 135               // F_KUB2 in t, n folded: fcomb_f_kub_t on F_KUB2's block
#define FCOMB_BENCH_F_KUB_C 136                // F_KUB's cubic expanded in c (lobe_forms.glsl): cancels near c = 1
#define FCOMB_BENCH_F_KUB2_C 137               // F_KUB2's cubic expanded in c, the paper's form: cancels likewise
#define FCOMB_BENCH_F_PIECES 110          // fcomb_f_pieces on the block copied once per invocation (selects)
#define FCOMB_BENCH_F_PIECES_INDEXED 111  // fcomb_f_pieces_at with coeff[i] loaded from the buffer (computed index)

// A probe for the per-pixel minimax F_COMB's cost (issue 13): its block from the n >= 3 segment's quadratics for
// every n, without the segment select (21 selects fewer). Wrong for n < 3 (conformance fails it there:
// tests/conform/shaders/broken_minimax_pp_one_segment.comp); timed to show what a one-segment block could cost.
FcombLobe fcomb_bench_minimax_pp_one_segment(float n) {
  n = clamp(n, 1.0, 10000.0);
  float x = 1.0 / n;
  vec4 h = FCOMB_MMPP_H_HEAD0 + x * (FCOMB_MMPP_H_HEAD1 + x * FCOMB_MMPP_H_HEAD2);
  vec4 b = FCOMB_MMPP_H_TAIL0 + x * (FCOMB_MMPP_H_TAIL1 + x * FCOMB_MMPP_H_TAIL2);
  return fcomb_minimax_pp_block(n, h, b);
}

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
    case FCOMB_BENCH_FAST_POW_BUILTIN_EXP2: return fcomb_fast_pow_builtin_exp2(c, lobe.shape.x);
    case FCOMB_BENCH_FAST_POW_BUILTIN_LOG2: return fcomb_fast_pow_builtin_log2(c, lobe.shape.x);
    case FCOMB_BENCH_F_KUB_T: return fcomb_f_kub_t(c, lobe);
    case FCOMB_BENCH_F_KUB2_T: return fcomb_f_kub_t(c, lobe);  // the same cubic lobe, min 1 included
    case FCOMB_BENCH_F_KUB_C: return fcomb_cubic_c_form(c, lobe);
    case FCOMB_BENCH_F_KUB2_C: return fcomb_cubic_c_form(c, lobe);
    case FCOMB_BENCH_F_COMB_T_FOLDED: return fcomb_f_comb_t_folded(c, lobe);
    case FCOMB_BENCH_F_KV_FOLDED: return fcomb_f_kv_folded(c, lobe.shape.x);
    case FCOMB_BENCH_SPHERICAL_GAUSSIAN_EXP2: return fcomb_spherical_gaussian_exp2(c, lobe.shape.x);
    case FCOMB_BENCH_EMPTY: return c;  // keeps the loop's dependency chain, costs nothing else
    case FCOMB_BENCH_F_COMB_BRANCH: return fcomb_f_comb_branch(c, lobe);
    case FCOMB_BENCH_F_COMB_BOTH: return fcomb_f_comb_both(c, lobe);
    case FCOMB_BENCH_F_COMB_BOTH_U: return fcomb_f_comb_both_u(c, lobe);
    case FCOMB_BENCH_SCHLICK_PRINTED: return fcomb_schlick_printed(c, lobe.shape.x);
    case FCOMB_BENCH_SCHLICK_N_FORM: return fcomb_schlick_n_form(c, lobe.shape.x);
    case FCOMB_BENCH_SCHLICK_FMA: return fcomb_schlick_fma(c, lobe.shape.x);
    case FCOMB_BENCH_SCHLICK_RCP: return fcomb_schlick_rcp(c, lobe.shape.x);
    case FCOMB_BENCH_SCHLICK_SWAPPED: return fcomb_schlick_swapped(c, lobe.shape.x);
    case FCOMB_BENCH_SCHLICK_T_CLAMPED: return fcomb_schlick_t_clamped(c, lobe.shape.x);
    case FCOMB_BENCH_SCHLICK_UNCLAMPED: return fcomb_schlick_unclamped(c, lobe.shape.x);
    case FCOMB_BENCH_SCHLICK_U_FORM: return fcomb_schlick_u_form(c, lobe.shape.x);
    case FCOMB_BENCH_F_COMB_T: return fcomb_f_comb_t(c, lobe);
    case FCOMB_BENCH_F_COMB_SELECT: return fcomb_f_comb_select(c, lobe);
    case FCOMB_BENCH_F_COMB_CQ_BOTH: return fcomb_f_comb_cq_both(c, lobe);
    case FCOMB_BENCH_F_COMB_MINIMAX_BOTH: return fcomb_f_comb_minimax_both(c, lobe);
    case FCOMB_BENCH_F_COMB_MINIMAX_SELECT: return fcomb_f_comb_minimax_select(c, lobe);
    case FCOMB_BENCH_F_COMB_MINIMAX_PP_BOTH: return fcomb_f_comb_minimax(c, fcomb_f_comb_minimax_from_n_both(lobe.shape.x));
    case FCOMB_BENCH_F_COMB_MINIMAX_PP_ONE_SEGMENT:
      return fcomb_f_comb_minimax(c, fcomb_bench_minimax_pp_one_segment(lobe.shape.x));
  }
  return fcomb_specular(model, c, lobe);
}

#endif  // FCOMB_BENCH_MODELS_GLSL
