// The spherical-Gaussian lobe exp(n (c - 1)) = exp(-u), the cheap c^n that engines use
// (Lagarde 2012, "Spherical Gaussian approximation for Blinn-Phong, Phong and Fresnel").
#pragma once

#include <cmath>

#include "lobe_variable.hpp"

namespace fcomb {

// Domain: any c (clamped to [0, 1]), n >= 1. Returns exactly 0 for c <= 0 like every fcomb model (the raw
// formula would give exp(-n) there).
inline double spherical_gaussian(double c, double n) {
  c = clamp_cosine(c);
  return c > 0.0 ? std::exp(-lobe_u(c, n)) : 0.0;
}

}  // namespace fcomb
