// F_KV: the quadratic 0.786 n c^2 + (1 - 0.786 n) c (paper sec. 2, after its refs. 11 and 16), clipped at 0.
// Factored exactly as c (1 - 0.786 u), u = n (1 - c): the same polynomial without its cancellation near c = 1.
#pragma once

#include <algorithm>

#include "lobe_variable.hpp"

namespace fcomb {

// The paper's slope: F_KV = c (1 - kFkvSlope * u). Equal to c^n to first order would need 1; 0.786 trades the
// epicenter's shape against where the parabola reaches zero (u = 1/0.786).
inline constexpr double kFkvSlope = 0.786;

// Domain: any c (clamped), n >= 1. Clipped to 0 where the parabola goes negative (c < 1 - 1/(0.786 n)).
// Convex with F(1) = 1 and F'(1) > 0, so F <= 1 on [0, 1] without a clamp.
inline double f_kv(double c, double n) {
  c = clamp_cosine(c);
  return std::max(0.0, c * (1.0 - kFkvSlope * lobe_u(c, n)));
}

}  // namespace fcomb
