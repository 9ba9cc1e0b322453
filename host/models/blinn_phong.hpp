// F_B: the exact Blinn-Phong lobe c^n, c = N.H (Blinn 1977). The reference every approximation is measured against.
#pragma once

#include <cmath>

#include "lobe_variable.hpp"

namespace fcomb {

// Domain: any c (clamped to [0, 1]), n > 0. Exact in double up to pow's rounding.
inline double blinn_phong(double c, double n) {
  c = clamp_cosine(c);
  return c > 0.0 ? std::pow(c, n) : 0.0;
}

}  // namespace fcomb
