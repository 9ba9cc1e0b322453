#ifndef FCOMB_F_KUB_GLSL
#define FCOMB_F_KUB_GLSL
#include "cubic.glsl"

// F_KUB, the cubic through (0, 0), (L, 1/18), (R, 1/2), (1, 1) (Romanyuk et al. 2023, sec. 2); coefficients from
// the host (FcombLobe.cubic, .shape.y = u_tail). Domain: any c (clamped), n in [1, 10000].
// Error vs the double formula: as fcomb_cubic_lobe. Error vs c^n: 0.106 max abs over n in [5, 256] (at the tail
// cut). Cost: fcomb_cubic_lobe + 1 add, 1 mul + clamp. fp16: yes (fcomb_f_kub_f16).
float fcomb_f_kub(float c, FcombLobe lobe) {
  c = fcomb_clamp_cosine(c);
  return fcomb_cubic_lobe(fcomb_lobe_u(c, lobe.shape.x), lobe.cubic, lobe.shape.y);
}

#endif  // FCOMB_F_KUB_GLSL
