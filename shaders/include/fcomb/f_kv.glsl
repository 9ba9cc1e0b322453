#ifndef FCOMB_F_KV_GLSL
#define FCOMB_F_KV_GLSL
#include "lobe.glsl"

// The paper's slope: F_KV = 0.786 n c^2 + (1 - 0.786 n) c (Romanyuk et al. 2023, sec. 2).
#define FCOMB_F_KV_SLOPE 0.786

// F_KV, the quadratic, factored exactly as c (1 - 0.786 u) and clipped at 0 (c < 1 - 1/(0.786 n)).
// Domain: any c (clamped), n >= 1. Result in [0, 1] (convex, F(1) = 1, F'(1) > 0).
// Error vs the double formula: <= 4 roundings of c (1 + 0.786 u) ~ 5e-7 absolute. Error vs c^n: 0.28 max abs
// (n >= 100), 3.0 % max relative in the epicenter. Cost: 2 add, 3 mul, 1 max (+ clamp: 1 cmp, 1 min, 1 select).
// fp16: yes (fcomb_f_kv_f16).
float fcomb_f_kv(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return max(0.0, c * (1.0 - FCOMB_F_KV_SLOPE * fcomb_lobe_u(c, n)));
}

#endif  // FCOMB_F_KV_GLSL
