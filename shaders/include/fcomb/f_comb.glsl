#ifndef FCOMB_F_COMB_GLSL
#define FCOMB_F_COMB_GLSL
#include "cubic.glsl"

// F_COMB (Romanyuk et al. 2023, sec. 3): F_KV in the epicenter (u <= u_connect), F_KUB2 in the falloff, 0 past
// F_KUB2's tail. Both sides are cubics in u (F_KV exactly, as FcombLobe.epicenter), so the junction selects a
// coefficient vector and one Horner runs: no divergent branch on SIMD hardware.
// Domain: any c (c > 1 acts as 1; c <= 0 and NaN give 0), n in [1, 10000]. Result in [0, 1].
// Error vs the double formula: as fcomb_cubic_lobe (<= 1.2e-6).
// Error vs c^n: 0.042 max abs over n in [5, 256] with exact coefficients (0.060 with the paper's fits).
// Cost: 1 add, 1 mul, 1 cmp, 1 select (u), 1 cmp + 4 select (coefficients), 3 mad, 1 cmp, 1 select.
// fp16: yes (fcomb_f_comb_f16).
float fcomb_f_comb(float c, FcombLobe lobe) {
  float u = fcomb_lobe_u_from_cosine(c, lobe.shape.x);
  vec4 k = u <= lobe.shape.z ? lobe.epicenter : lobe.cubic;
  return fcomb_cubic_lobe(u, k, lobe.shape.y);
}

#endif  // FCOMB_F_COMB_GLSL
