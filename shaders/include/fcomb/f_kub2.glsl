#ifndef FCOMB_F_KUB2_GLSL
#define FCOMB_F_KUB2_GLSL
#include "cubic.glsl"

// F_KUB2, the modified cubic through (0, 0), (L, 1/32), (R, 1/8), (cos E, 0.6) (Romanyuk et al. 2023, sec. 3);
// meant for the falloff only: it reaches ~0.84, not 1, at c = 1 (but 1.0005 with a small bump for n < 1.5,
// hence the min). Domain: any c (c > 1 acts as 1; c <= 0 and NaN give 0), n in [1, 10000]. Result in [0, 1].
// Error vs the double formula: as fcomb_cubic_lobe. Error vs c^n: 0.16 max abs (at the peak).
// Cost: as fcomb_f_kub (the same code on F_KUB2's block). fp16: yes (fcomb_f_kub2_f16).
float fcomb_f_kub2(float c, FcombLobe lobe) {
  return min(fcomb_cubic_lobe(fcomb_lobe_u_from_cosine(c, lobe.shape.x), lobe.cubic, lobe.shape.y), 1.0);
}

#endif  // FCOMB_F_KUB2_GLSL
