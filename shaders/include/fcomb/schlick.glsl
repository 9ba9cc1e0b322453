#ifndef FCOMB_SCHLICK_GLSL
#define FCOMB_SCHLICK_GLSL
#include "lobe.glsl"

// Schlick's rational lobe c / (n - n c + c) (Schlick, Graphics Gems IV, 1994), as c / (u + c).
// Domain: any c (clamped), n >= 1; the denominator is >= min(1, n) > 0 on [0, 1].
// Error vs the double formula: <= 5.5 ULP of the result (u: 1 rounding, add: 1, division: 2.5 ULP).
// Error vs c^n: 0.20 max abs for every n >= 32 (it does not shrink with n). Cost: 2 add, 1 mul, 1 div.
// fp16: not provided (rational, and its error is dominated by the model).
float fcomb_schlick(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c / (fcomb_lobe_u(c, n) + c);
}

#endif  // FCOMB_SCHLICK_GLSL
