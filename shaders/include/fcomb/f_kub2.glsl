#ifndef FCOMB_F_KUB2_GLSL
#define FCOMB_F_KUB2_GLSL
#include "cubic.glsl"

// F_KUB2, the modified cubic through (0, 0), (L, 1/32), (R, 1/8), (cos E, 0.6) (Romanyuk et al. 2023, sec. 3);
// meant for the falloff only: it reaches ~0.84, not 1, at c = 1. Domain: any c (clamped), n in [1, 10000].
// Error vs the double formula: as fcomb_cubic_lobe. Error vs c^n: 0.16 max abs (at the peak).
// Cost: as fcomb_f_kub. fp16: yes (fcomb_f_kub2_f16).
float fcomb_f_kub2(float c, FcombLobe lobe) {
  c = fcomb_clamp_cosine(c);
  return fcomb_cubic_lobe(fcomb_lobe_u(c, lobe.shape.x), lobe.cubic, lobe.shape.y);
}

#endif  // FCOMB_F_KUB2_GLSL
