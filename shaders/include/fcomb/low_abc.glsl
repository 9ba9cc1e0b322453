// Löw et al.'s microfacet BRDF with the ABC-like distribution (J. Löw, J. Kronander, A. Ynnerman, J. Unger, "BRDF
// Models for Accurate and Efficient Rendering of Glossy Surfaces", ACM TOG 31(1), 2012), with Schlick's F and the
// Cook-Torrance G of cook_torrance.glsl. Double-precision references: host/models/low_abc.hpp.
// Library GLSL: no #version, no bindings; Vulkan GLSL 450 and GLSL ES 3.00 and later.
// Error bounds: derived from the Vulkan precision rules, not measured function by function (as cook_torrance.glsl).
#ifndef FCOMB_LOW_ABC_GLSL
#define FCOMB_LOW_ABC_GLSL
#include "cook_torrance.glsl"

// Renderer model id (a BRDF, not a lobe of c alone: not in fcomb::Model or lobe.glsl; fcomb conform runs it as
// the variant low_abc with its own kernel, shaders/conform/evaluate_brdf.comp).
#define FCOMB_MODEL_LOW_ABC 21

// The ABC-like distribution S(f) = A / (1 + B f^2)^C at f = sqrt(1 - N.H), as the paper prints it:
//   S = A / (1 + B (1 - N.H))^C.
// (Read as S(f) = A / (1 + B f)^C with f = sqrt(1 - N.H) unsquared it has a cusp at the peak; that reading exists
// only on the CPU, fcomb::AbcArgument::linear.) A, B, C from the host: fcomb::low_abc_from_shininess (C = 2 by
// default, B so that the half-width equals c^n's, A normalising S as a microfacet distribution).
// Domain: any NoH (clamped to [0, 1]; NaN as 0), A, B, C > 0. 1 + B x >= 1, so pow's base is never 0 or negative.
// Error against s_abc() (Vulkan rules: log2 2^-21 absolute on [0.5, 2), else 3 ULP; exp2 (3 + 2|z|) ULP,
// z = C log2(1 + B x)): relative <= C (1 ULP + ln2 2^-21) + (3 + 2|z|) ULP near the peak (2e-6 at C = 2), and
// <= (C + 3 + (2 + 3 ln2 C)|z|) ULP beyond 1 + B x = 2.
// Cost: 1 cmp, 1 min, 1 select, 1 add, 1 fma, pow (log2 + mul + exp2), 1 mul. fp16: no.
float fcomb_s_abc(float NoH, float A, float B, float C) {
  float x = 1.0 - fcomb_clamp_cosine(NoH);
  return A * pow(1.0 + B * x, -C);
}

// Löw et al.'s specular term in the paper's form: f = S F G / ((N.L)(N.V)) [1/sr]. With S normalised this is 4x
// the Cook-Torrance microfacet form with the same distribution; the renderer's specular scale absorbs the constant.
// Domain and clamps as fcomb_cook_torrance (NoL <= 0 or NaN gives 0; denominators at least FCOMB_MIN_BRDF_COSINE);
// f0 in [0, 1].
// Error against low_abc(): relative <= S's bound + 13 ULP (F, G, 3 mul, 1 div).
// Cost: S + F + G + 2 floors + 3 mul + 1 div + 1 cmp + 1 select (~ 35 ALU, log2 + exp2, 2 div).
float fcomb_low_abc(float NoL, float NoV, float NoH, float VoH, float A, float B, float C, float f0) {
  if (!(NoL > 0.0)) return 0.0;
  float nl = fcomb_brdf_cosine_floor(NoL, FCOMB_MIN_BRDF_COSINE);
  float nv = fcomb_brdf_cosine_floor(NoV, FCOMB_MIN_BRDF_COSINE);
  float s = fcomb_s_abc(NoH, A, B, C);
  float f = fcomb_f_schlick(VoH, f0);
  float g = fcomb_g_cook_torrance(NoH, nv, nl, VoH);
  return s * f * g / (nl * nv);
}

#endif  // FCOMB_LOW_ABC_GLSL
