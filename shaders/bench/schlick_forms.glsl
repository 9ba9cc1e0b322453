#ifndef FCOMB_BENCH_SCHLICK_FORMS_GLSL
#define FCOMB_BENCH_SCHLICK_FORMS_GLSL
// Other spellings of Schlick's lobe c / (n - n c + c) (Schlick, Graphics Gems IV, 1994) than the library's
// (1 - t) / (n t + 1 - t) (fcomb/schlick.glsl), for the benchmark: the same function in exact arithmetic, a different
// instruction sequence for the compiler (issue 14: on lavapipe the spelling was reported to change the cost up to
// threefold). Not part of the library. Float32 error of each, against the double formula, is in
// tests/schlick_forms_test.cpp: the forms that compute n - n c lose up to n * 2^-24 near c = 1 (cancellation),
// the library's t form and the u form keep 7.5 and 5.5 ULP.
#include "fcomb/lobe.glsl"

// The library's form until issue 14: c / (u + c) with u = n (1 - c), from the clamped cosine. The same roundings
// as the library's t form; on lavapipe 2.5x its cost.
float fcomb_schlick_u_form(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c / (fcomb_lobe_u(c, n) + c);
}

// The formula as printed: n - n c cancels near c = 1. Cost: 1 mul, 2 add, 1 div, the clamp.
float fcomb_schlick_printed(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c / (n - n * c + c);
}

// n + c (1 - n): one multiply-add on a per-material constant (1 - n); cancels like the printed form.
float fcomb_schlick_n_form(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c / (n + c * (1.0 - n));
}

// The library's arithmetic with the multiply-add written out: fma(n, 1 - c, c), one rounding fewer than u + c.
float fcomb_schlick_fma(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c / fma(n, 1.0 - c, c);
}

// The library's arithmetic, c / (u + c), with the reciprocal taken by a separate instruction: the division
// spelled as c * (1 / d), which compilers may not do themselves under IEEE rules.
float fcomb_schlick_rcp(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c * (1.0 / (n * (1.0 - c) + c));
}

// The library's arithmetic with the addition's operands swapped, c + n (1 - c): the same roundings, a different
// expression tree (a compiler pattern that matches a * (1 - b) + b, a lerp, no longer applies).
float fcomb_schlick_swapped(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c / (c + n * (1.0 - c));
}

// t = 1 - c saturated straight from the raw cosine, and c taken back as 1 - t: the clamp moved onto t.
float fcomb_schlick_t_clamped(float c, float n) {
  float t = clamp(1.0 - c, 0.0, 1.0);
  return (1.0 - t) / (n * t + (1.0 - t));
}

// A probe, not a usable lobe (no clamp: c outside [0, 1] is not handled): the library's arithmetic alone.
float fcomb_schlick_unclamped(float c, float n) {
  return c / (n * (1.0 - c) + c);
}

#endif  // FCOMB_BENCH_SCHLICK_FORMS_GLSL
