#ifndef FCOMB_F_COMB_GLSL
#define FCOMB_F_COMB_GLSL
#include "f_kv.glsl"

// F_COMB (Romanyuk et al. 2023, sec. 3): F_KV in the epicenter (u <= u_connect), F_KUB2 in the falloff, 0 past
// F_KUB2's tail. Both sides vanish at c = 0, so both are c times a polynomial in u = n (1 - c): F_KV is
// c (1 - 0.786 u), and F_KUB2's c-form A c^3 + B c^2 + C c is c (q0 + q1 u + q2 u^2) (the host divides its cubic
// in u by c = 1 - u/n: FcombLobe.cubic = (q0, q1, q2, 0)). So the junction picks three coefficients, two of them
// against constants, and a two-step Horner and one multiply by c run: the same function as the two-cubic select
// over F_COMB's cubics in u (fcomb_two_cubic_lobe), with three block coefficients live instead of eight (why that
// matters, and the timings: docs/lavapipe-costs.md, finding 3 and the formulation table).
// The quotients are copied to locals so that glslang emits selects, not branches.
// Domain: any c (c > 1 acts as 1; c <= 0 and NaN give 0), n in [1, 10000]. Result in [0, 1].
// Error vs the double formula (float32): <= 1.2e-6 absolute for n in [1, 10000] (q's Horner: 4 roundings on
// terms summing to <= 3, the product by c one more, u's rounding through q'; `fcomb conform` derives the
// per-input bound, host/conform/tolerance.cpp).
// Error vs c^n: 0.042 max abs over n in [5, 256] with exact coefficients (0.060 with the paper's fits).
// Cost: 1 add, 1 mul, 1 cmp, 1 select (u), 1 cmp + 3 select (coefficients), 2 mad, 1 min, 1 mul, 1 max, 1 cmp,
// 1 select. fp16: yes (fcomb_f_comb_f16).
float fcomb_f_comb(float c, FcombLobe lobe) {
  float q0_tail = lobe.cubic.x;
  float q1_tail = lobe.cubic.y;
  float q2_tail = lobe.cubic.z;
  float u = fcomb_lobe_u_from_cosine(c, lobe.shape.x);
  bool epicenter = u <= lobe.shape.z;
  float q0 = epicenter ? 1.0 : q0_tail;
  float q1 = epicenter ? -FCOMB_F_KV_SLOPE : q1_tail;
  float q2 = epicenter ? 0.0 : q2_tail;
  float f = max(min(c, 1.0) * (q0 + u * (q1 + u * q2)), 0.0);
  return u < lobe.shape.y ? f : 0.0;
}

#endif  // FCOMB_F_COMB_GLSL
