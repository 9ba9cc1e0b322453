#ifndef FCOMB_BENCH_FAST_POW_FORMS_GLSL
#define FCOMB_BENCH_FAST_POW_FORMS_GLSL
// Probes for the benchmark, not part of the library: the fast pow (fcomb/fast_pow.glsl) with one of its two halves
// put back to the driver's builtin, so the report shows which half its saving comes from. Their error is the
// half that stays approximate (log2: 1.8e-4 of c^n; exp2: 1.03e-4 relative), not fast_pow's.
#include "fcomb/fast_pow.glsl"

// The fitted log2, the builtin exp2. Cost: fast_pow's less its exp2 (9 ops), plus exp2, 1 cmp and 1 select.
float fcomb_fast_pow_builtin_exp2(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c > 0.0 ? exp2(n * fcomb_fast_pow_log2(c)) : 0.0;
}

// The builtin log2, the fitted exp2. Cost: fast_pow's less its log2 (10 ops), plus log2, 1 cmp and 1 select.
float fcomb_fast_pow_builtin_log2(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c > 0.0 ? fcomb_fast_pow_exp2(n * log2(c)) : 0.0;
}

#endif  // FCOMB_BENCH_FAST_POW_FORMS_GLSL
