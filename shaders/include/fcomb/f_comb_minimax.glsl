#ifndef FCOMB_F_COMB_MINIMAX_GLSL
#define FCOMB_F_COMB_MINIMAX_GLSL
#include "cubic.glsl"

// The minimax F_COMB (fcomb, beyond the paper): F_COMB's shape -- a quadratic at the peak, a cubic in the
// falloff, 0 in the tail -- with coefficients, junction and tail fitted per n by minimax against c^n on the host
// (host/models/f_comb_minimax.hpp: FcombLobe.epicenter = the quadratic, .cubic = the cubic, .shape.z = junction).
// Domain: any c (c > 1 acts as 1; c <= 0 and NaN give 0), n in [1, 10000]. Result in [0, 1].
// Error vs c^n: <= 0.0052 max abs for every n in [1, 10000] (0.0018 at n = 5), 8x below F_COMB's 0.042; F jumps
// by 2E (<= 0.0104) at the junction. Error vs the double formula: as fcomb_cubic_lobe.
// The coefficient select of fcomb_two_cubic_lobe with the head's first and last coefficients (1 and 0, exactly,
// in every block) as constants: the same roundings, and two fewer block values for the compiler to keep live across
// the evaluations (what that saves: docs/lavapipe-costs.md, finding 3). Its cubics do not vanish at c = 0, so
// F_COMB's c q(u) form does not apply. The block values are copied to locals so that glslang emits selects.
// Cost: 1 add, 1 mul, 1 cmp, 1 select (u), 1 cmp + 4 select (2 against constants), 3 mad, 1 max, 1 cmp,
// 1 select. fp16: yes (fcomb_f_comb_minimax_f16).
float fcomb_f_comb_minimax(float c, FcombLobe lobe) {
  float a1 = lobe.epicenter.y;
  float a2 = lobe.epicenter.z;
  float b0 = lobe.cubic.x;
  float b1 = lobe.cubic.y;
  float b2 = lobe.cubic.z;
  float b3 = lobe.cubic.w;
  float u = fcomb_lobe_u_from_cosine(c, lobe.shape.x);
  bool head = u <= lobe.shape.z;
  float k0 = head ? 1.0 : b0;
  float k1 = head ? a1 : b1;
  float k2 = head ? a2 : b2;
  float k3 = head ? 0.0 : b3;
  return fcomb_cubic_lobe(u, vec4(k0, k1, k2, k3), lobe.shape.y);
}

#endif  // FCOMB_F_COMB_MINIMAX_GLSL
