#ifndef FCOMB_F16_GLSL
#define FCOMB_F16_GLSL
// The float16 path for the polynomial models (F_KV, F_KUB, F_KUB2, F_COMB, the minimax F_COMB). The including
// shader must enable GL_EXT_shader_explicit_arithmetic_types_float16 (and the device shaderFloat16) before this
// include.
//
// These take t = 1 - c, not c: float16's step just below 1 is 2^-11, so c itself cannot resolve a lobe narrower
// than ~1/2000 (c^100 jumps 5 % per ULP of c, c^1000 39 %). Compute t in float32, or as |N x H|^2 / (1 + N.H)
// (Lagrange identity, no cancellation), then convert. t is clamped to [0, 1]; NaN gives t = 1 (lobe 0).
// Error vs the double formula: ~2^-11 relative per rounding on terms summing to <= 5; measured by `fcomb conform`
// (README "float16"). n is stored in float16: exact up to 2048 for integers, 8-unit steps from 8192.
#include "lobe.glsl"

#ifndef GL_EXT_shader_explicit_arithmetic_types_float16
#error "fcomb/f16.glsl needs #extension GL_EXT_shader_explicit_arithmetic_types_float16 : require"
#endif

struct FcombLobe16 {
  f16vec4 cubic;
  f16vec4 epicenter;
  f16vec4 shape;
};

// Cost: 3 conversions (vec4); do it once per material, not per pixel, where the compiler cannot hoist it.
FcombLobe16 fcomb_lobe16(FcombLobe lobe) {
  return FcombLobe16(f16vec4(lobe.cubic), f16vec4(lobe.epicenter), f16vec4(lobe.shape));
}

// t clamped to [0, 1], NaN -> 1. Cost: 1 cmp, 1 max, 1 select.
float16_t fcomb_clamp_t_f16(float16_t t) {
  return t < float16_t(1.0) ? max(t, float16_t(0.0)) : float16_t(1.0);
}

// Unlike the float32 path this one clamps: float16 rounding (~2e-3) exceeds the tail rule's positive margin.
// Cost: 3 mad, 1 cmp, 1 select, 1 clamp (float16).
float16_t fcomb_cubic_lobe_f16(float16_t u, f16vec4 b, float16_t u_tail) {
  float16_t p = b.x + u * (b.y + u * (b.z + u * b.w));
  return u < u_tail ? clamp(p, float16_t(0.0), float16_t(1.0)) : float16_t(0.0);
}

// F_KV = c (1 - 0.786 u), c = 1 - t, u = n t. Cost: 2 add, 3 mul, 1 max (+ t clamp).
float16_t fcomb_f_kv_f16(float16_t t, float16_t n) {
  t = fcomb_clamp_t_f16(t);
  return max(float16_t(0.0), (float16_t(1.0) - t) * (float16_t(1.0) - float16_t(0.786) * (n * t)));
}

// F_KUB and F_KUB2 (coefficients from the host). Cost: 1 mul + fcomb_cubic_lobe_f16 (+ t clamp).
float16_t fcomb_f_kub_f16(float16_t t, FcombLobe16 lobe) {
  t = fcomb_clamp_t_f16(t);
  return fcomb_cubic_lobe_f16(lobe.shape.x * t, lobe.cubic, lobe.shape.y);
}
float16_t fcomb_f_kub2_f16(float16_t t, FcombLobe16 lobe) {
  return fcomb_f_kub_f16(t, lobe);
}

// F_COMB as c q(u) (fcomb_f_comb: FcombLobe.cubic holds F_KUB2's quotient q0..q2), c = 1 - t, u = n t; clamped
// to [0, 1] as fcomb_cubic_lobe_f16. Cost: 1 mul, 1 cmp, 3 select, 2 mad, 1 add, 1 mul, 1 cmp, 1 select, 1 clamp
// (+ t clamp).
float16_t fcomb_f_comb_f16(float16_t t, FcombLobe16 lobe) {
  t = fcomb_clamp_t_f16(t);
  float16_t u = lobe.shape.x * t;
  float16_t q0_tail = lobe.cubic.x;
  float16_t q1_tail = lobe.cubic.y;
  float16_t q2_tail = lobe.cubic.z;
  bool epicenter = u <= lobe.shape.z;
  float16_t q0 = epicenter ? float16_t(1.0) : q0_tail;
  float16_t q1 = epicenter ? float16_t(-0.786) : q1_tail;
  float16_t q2 = epicenter ? float16_t(0.0) : q2_tail;
  float16_t f = clamp((float16_t(1.0) - t) * (q0 + u * (q1 + u * q2)), float16_t(0.0), float16_t(1.0));
  return u < lobe.shape.y ? f : float16_t(0.0);
}

// The minimax F_COMB: coefficient select between the head quadratic and the tail cubic (fcomb_two_cubic_lobe).
// Cost: 1 mul, 1 cmp, 4 select, fcomb_cubic_lobe_f16 (+ t clamp).
float16_t fcomb_f_comb_minimax_f16(float16_t t, FcombLobe16 lobe) {
  t = fcomb_clamp_t_f16(t);
  float16_t u = lobe.shape.x * t;
  f16vec4 head = lobe.epicenter;
  f16vec4 tail = lobe.cubic;
  f16vec4 k = u <= lobe.shape.z ? head : tail;
  return fcomb_cubic_lobe_f16(u, k, lobe.shape.y);
}

// The float16 model by GLSL id (the catalogue's kFloat16 rows), shared by the conformance and throughput
// kernels; with a constant id the switch folds away.
// Other ids: the caller's `fallback`. Cost: the model's.
float16_t fcomb_specular_f16(int model, float16_t t, FcombLobe16 lobe, float16_t fallback) {
  switch (model) {
    case FCOMB_MODEL_F_KV: return fcomb_f_kv_f16(t, lobe.shape.x);
    case FCOMB_MODEL_F_KUB: return fcomb_f_kub_f16(t, lobe);
    case FCOMB_MODEL_F_KUB2: return fcomb_f_kub2_f16(t, lobe);
    case FCOMB_MODEL_F_COMB: return fcomb_f_comb_f16(t, lobe);
    case FCOMB_MODEL_F_COMB_MINIMAX: return fcomb_f_comb_minimax_f16(t, lobe);
  }
  return fallback;
}

#endif  // FCOMB_F16_GLSL
