#ifndef FCOMB_SCHLICK_GLSL
#define FCOMB_SCHLICK_GLSL
#include "lobe.glsl"

// Schlick's rational lobe c / (n - n c + c) (Schlick, Graphics Gems IV, 1994), written in t = 1 - c as
// (1 - t) / (n t + (1 - t)). t is saturated straight from the raw cosine, so c > 1 gives the peak 1 and c <= 0 or
// NaN gives 0. For c in [0.5, 1], 1 - c is exact (Sterbenz) and 1 - t gives c back exactly; below 0.5 both
// roundings together move c by at most 2^-25 absolute. Never n - n c: that cancels near c = 1 (n 2^-25 absolute).
// Kept because it is stable and NaN gives 0; the other stable spellings cost the same and would do as well (the
// candidates and their float32 errors: shaders/bench/schlick_forms.glsl, tests/schlick_forms_test.cpp; their
// timings: docs/lavapipe-costs.md, the formulation table).
// Domain: any c, n >= 1; the denominator n t + 1 - t >= 1 on [0, 1].
// Error vs the double formula: <= 7.5 ULP of the result (t 1, 1 - t 1, n t 1, the sum 1, the quotient 2.5, and
// 1 for t's own rounding seen through n t), plus 2^-25 / (n t + 1 - t) absolute for c < 0.5; measured 8.9e-8 max
// abs over n in [1, 10000] (tests/schlick_forms_test.cpp).
// Error vs c^n: 0.20 max abs for every n >= 32 (it does not shrink with n). Cost: 3 add, 1 mul, 1 div, 1 cmp,
// 1 select, 1 max. fp16: not provided (rational, and its error is dominated by the model).
float fcomb_schlick(float c, float n) {
  float t = 1.0 - c;
  t = t < 1.0 ? max(t, 0.0) : 1.0;  // NaN c: NaN t fails the compare, t = 1, result 0
  float c1 = 1.0 - t;
  return c1 / (n * t + c1);
}

#endif  // FCOMB_SCHLICK_GLSL
