#ifndef FCOMB_F_KUB_GLSL
#define FCOMB_F_KUB_GLSL
#include "cubic.glsl"

// F_KUB, the cubic through (0, 0), (L, 1/18), (R, 1/2), (1, 1) (Romanyuk et al. 2023, sec. 2); coefficients from
// the host (FcombLobe.cubic, .shape.y = u_tail). Domain: any c (c > 1 acts as 1; c <= 0 and NaN give 0),
// n in [1, 10000]. Result in [0, 1]. Error vs the double formula: as fcomb_cubic_lobe. Error vs c^n: 0.106 max
// abs over n in [5, 256] (at the tail cut). The min guards coefficients whose b0 = A + B + C is a hair above 1
// (the printed closed forms at n ~ 10^4 carry 1e-6 there). Cost: 1 add, 1 mul, 1 cmp, 1 select (u), 3 mad, 1 max,
// 1 cmp, 1 select (fcomb_cubic_lobe), 1 min.
// fp16: yes (fcomb_f_kub_f16).
float fcomb_f_kub(float c, FcombLobe lobe) {
  return min(fcomb_cubic_lobe(fcomb_lobe_u_from_cosine(c, lobe.shape.x), lobe.cubic, lobe.shape.y), 1.0);
}

#endif  // FCOMB_F_KUB_GLSL
