#ifndef FCOMB_BLINN_PHONG_GLSL
#define FCOMB_BLINN_PHONG_GLSL
#include "lobe.glsl"

// F_B = c^n, the exact Blinn-Phong lobe (Blinn 1977), c = N.H.
// Domain: any c (clamped), n >= 1. Error: pow is exp2(n log2 c); Vulkan allows log2 2^-21 absolute on
// [0.5, 2) and exp2 (3 + 2|x|) ULP, so the relative error bound grows like n ln2 2^-21 (2e-5 at n = 32,
// 7e-4 at n = 2048; README "Conformance"). pow(0, n) is undefined in GLSL, hence the guard.
// Cost: 1 cmp, 1 min, 1 select, pow (log2 + mul + exp2), 1 select. fp16: no (c^n needs c's full precision).
float fcomb_blinn_phong(float c, float n) {
  c = fcomb_clamp_cosine(c);
  return c > 0.0 ? pow(c, n) : 0.0;
}

#endif  // FCOMB_BLINN_PHONG_GLSL
