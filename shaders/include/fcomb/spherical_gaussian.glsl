#ifndef FCOMB_SPHERICAL_GAUSSIAN_GLSL
#define FCOMB_SPHERICAL_GAUSSIAN_GLSL
#include "lobe.glsl"

// The spherical-Gaussian lobe exp(n (c - 1)) = exp(-u) (Lagarde 2012), 0 for c <= 0.
// Domain: any c (clamped), n >= 1. Error vs the double formula: (3 + 3u) ULP relative (exp: 3 + 2|x|; u: 1);
// absolute < 4e-7. Error vs c^n: 0.058 at n = 5, 0.0034 at n = 80, 3e-4 at n = 1000.
// Cost: 1 add, 1 mul, exp (1 mul + exp2), 1 select. fp16: not provided.
float fcomb_spherical_gaussian(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c > 0.0 ? exp(-fcomb_lobe_u(c, n)) : 0.0;
}

#endif  // FCOMB_SPHERICAL_GAUSSIAN_GLSL
