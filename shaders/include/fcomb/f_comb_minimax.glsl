#ifndef FCOMB_F_COMB_MINIMAX_GLSL
#define FCOMB_F_COMB_MINIMAX_GLSL
#include "cubic.glsl"

// The minimax F_COMB (fcomb, beyond the paper): F_COMB's shape -- a quadratic at the peak, a cubic in the
// falloff, 0 in the tail -- with coefficients, junction and tail fitted per n by minimax against c^n on the host
// (host/models/f_comb_minimax.hpp: FcombLobe.epicenter = the quadratic, .cubic = the cubic, .shape.z = junction).
// Domain: any c (c > 1 acts as 1; c <= 0 and NaN give 0), n in [1, 10000]. Result in [0, 1].
// Error vs c^n: <= 0.0052 max abs for every n in [1, 10000] (0.0018 at n = 5), 8x below F_COMB's 0.042; F jumps
// by 2E (<= 0.0104) at the junction. Error vs the double formula: as fcomb_cubic_lobe. Cost: fcomb_two_cubic_lobe
// (its cubics do not vanish at c = 0, so F_COMB's c q(u) form does not apply). fp16: yes
// (fcomb_f_comb_minimax_f16).
float fcomb_f_comb_minimax(float c, FcombLobe lobe) {
  return fcomb_two_cubic_lobe(c, lobe);
}

#endif  // FCOMB_F_COMB_MINIMAX_GLSL
