#ifndef FCOMB_CUBIC_GLSL
#define FCOMB_CUBIC_GLSL
#include "lobe.glsl"

// The cubic lobe in its stable form p(u) = b0 + u (b1 + u (b2 + u b3)), 0 from the tail u_tail on.
// The paper's c-form A c^3 + B c^2 + C c has coefficients ~1e5 at n = 1000 that cancel to ~1 near c = 1
// (float32 Horner in c loses 0.03 there); the b_k are O(1) for every n and u is small where the lobe is large.
// The max guards rounding where the tail is a zero of p (2 < n < 3) or a minimum barely above 0 (n ~ 3). No
// clamp at 1: p <= b0 (the cubic decreases from its peak), and the minimax F_COMB's pieces stay <= 1
// (host/models/f_comb_minimax.hpp); F_KUB and F_KUB2, whose b0 can exceed 1 by a hair or (F_KUB2, n < 1.5) by
// 5e-4, apply min(p, 1) themselves.
// NaN u gives 0.
// Error vs the double formula (float32): <= 1.2e-6 absolute for n in [1, 10000] (Horner: 6 roundings on terms
// summing to <= 5, plus b_k and u rounding; measured by `fcomb conform`). Cost: 3 mad (or 3 mul + 3 add),
// 1 max, 1 cmp, 1 select.
float fcomb_cubic_lobe(float u, vec4 b, float u_tail) {
  float p = b.x + u * (b.y + u * (b.z + u * b.w));
  return u < u_tail ? max(p, 0.0) : 0.0;
}

// A head cubic up to the junction, a tail cubic up to the cut, 0 beyond: the block read as two cubics in u
// (FcombLobe.epicenter up to shape.z, .cubic up to shape.y). The junction selects a coefficient vector and one
// Horner runs: no divergent branch on SIMD hardware. The generic evaluation of a two-cubic block (any LobeShape
// that fcomb::gpu::lobe_params writes as cubics). F_COMB and the minimax F_COMB have forms of their own that read
// fewer block values (fcomb_f_comb, fcomb_f_comb_minimax; why: docs/lavapipe-costs.md, finding 3).
// Domain: any c (c > 1 acts as 1; c <= 0 and NaN give 0), n in [1, 10000]. Result >= 0.
// Error vs the double formula: as fcomb_cubic_lobe. Cost: 1 add, 1 mul, 1 cmp, 1 select (u), 1 cmp + 4 select
// (coefficients), 3 mad, 1 max, 1 cmp, 1 select.
float fcomb_two_cubic_lobe(float c, FcombLobe lobe) {
  float u = fcomb_lobe_u_from_cosine(c, lobe.shape.x);
  vec4 head = lobe.epicenter;
  vec4 tail = lobe.cubic;
  vec4 k = u <= lobe.shape.z ? head : tail;
  return fcomb_cubic_lobe(u, k, lobe.shape.y);
}

#endif  // FCOMB_CUBIC_GLSL
