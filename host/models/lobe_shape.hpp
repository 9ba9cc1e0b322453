// The one description every host-coefficient lobe model produces (F_KUB, F_KUB2, F_COMB, minimax F_COMB): in
// u = n (1 - c), a head cubic up to a junction, a tail cubic up to a cut, 0 beyond. It is what the GPU evaluates
// (gpu::lobe_params writes it into FcombLobe: the cubics as they are, or a c-factored shape's quotients), so the
// GPU block, the conformance tolerances and the error grid read this and not each model's own parameters.
#pragma once

#include <array>

namespace fcomb {

struct LobeShape {
  double n = 0.0;
  std::array<double, 4> head{};  // h0 + u (h1 + u (h2 + u h3)) for u <= u_junction
  std::array<double, 4> tail{};  // b0 + u (b1 + u (b2 + u b3)) for u_junction < u < u_tail
  double u_junction = -1.0;      // < 0: no head (a single cubic: F_KUB, F_KUB2)
  double u_tail = 0.0;           // 0 for u >= u_tail
  // Both cubics vanish at c = 0 (u = n), so each is c q(u) with q a quadratic, and the GPU evaluates them that
  // way (F_COMB: the head is c (1 - 0.786 u), the tail F_KUB2's c-form A c^3 + B c^2 + C c has no constant term):
  // gpu::lobe_params stores the tail's q, the shader the head's constants (fcomb/f_comb.glsl).
  bool c_factored = false;

  bool has_head() const { return u_junction >= 0.0; }
  // The polynomial that applies at u (head or tail; the caller handles the cut at u_tail).
  const std::array<double, 4>& piece_at(double u) const { return u <= u_junction ? head : tail; }
};

// One cubic of the shape at u, unclamped, by Horner in double (the GPU's order of operations).
inline double lobe_polynomial(const std::array<double, 4>& p, double u) {
  return ((p[3] * u + p[2]) * u + p[1]) * u + p[0];
}

// p(u) = (1 - u/n) q(u) + r u^3 by synthetic division: q = (q0, q1, q2) and the remainder r, which is 0 (to
// rounding) exactly when p vanishes at u = n (c = 0).
struct CQuotient {
  std::array<double, 3> q{};
  double remainder = 0.0;
};
inline CQuotient c_quotient(const std::array<double, 4>& p, double n) {
  CQuotient d;
  d.q[0] = p[0];
  d.q[1] = p[1] + d.q[0] / n;
  d.q[2] = p[2] + d.q[1] / n;
  d.remainder = p[3] + d.q[2] / n;
  return d;
}

}  // namespace fcomb
