// Schlick's rational approximation c / (n - n c + c) (Schlick, "A Fast Alternative to Phong's Specular Model",
// Graphics Gems IV, 1994), written as c / (u + c) with u = n (1 - c): the paper's form, without its cancellation.
#pragma once

#include "lobe_variable.hpp"

namespace fcomb {

// Domain: any c (clamped), n >= 1. The denominator u + c >= min(1, n) > 0 on [0, 1], so no division by zero.
inline double schlick(double c, double n) {
  c = clamp_cosine(c);
  return c / (lobe_u(c, n) + c);
}

}  // namespace fcomb
