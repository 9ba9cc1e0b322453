// The one description every host-coefficient lobe model produces (F_KUB, F_KUB2, F_COMB, minimax F_COMB): in
// u = n (1 - c), a head cubic up to a junction, a tail cubic up to a cut, 0 beyond. It is what the GPU evaluates
// (gpu::lobe_params writes it into FcombLobe unchanged), so the GPU block, the conformance tolerances, the error
// grid and the export read this and not each model's own parameters.
#pragma once

#include <array>

namespace fcomb {

struct LobeShape {
  double n = 0.0;
  std::array<double, 4> head{};  // h0 + u (h1 + u (h2 + u h3)) for u <= u_junction
  std::array<double, 4> tail{};  // b0 + u (b1 + u (b2 + u b3)) for u_junction < u < u_tail
  double u_junction = -1.0;      // < 0: no head (a single cubic: F_KUB, F_KUB2)
  double u_tail = 0.0;           // 0 for u >= u_tail

  bool has_head() const { return u_junction >= 0.0; }
  // The polynomial that applies at u (head or tail; the caller handles the cut at u_tail).
  const std::array<double, 4>& piece_at(double u) const { return u <= u_junction ? head : tail; }
};

// One cubic of the shape at u, unclamped, by Horner in double (the GPU's order of operations).
inline double lobe_polynomial(const std::array<double, 4>& p, double u) {
  return ((p[3] * u + p[2]) * u + p[1]) * u + p[0];
}

}  // namespace fcomb
