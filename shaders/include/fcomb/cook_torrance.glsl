// Torrance-Sparrow / Cook-Torrance microfacet specular: Beckmann D, Schlick F, Cook-Torrance G, as separate small
// functions (Filament style) and the full BRDF. Double-precision references: host/models/cook_torrance.hpp.
// Library GLSL: no #version, no bindings; Vulkan GLSL 450 and GLSL ES 3.00 and later.
// The error bounds below are derived from the Vulkan precision rules, not measured function by function; fcomb
// conform checks the whole BRDF (variant cook_torrance, shaders/conform/evaluate_brdf.comp) against the double one
// with its own derived bound (host/conform/tolerance.hpp, expected_brdf_values), and
// tests/render/pbr_render_test.cpp compares whole renders with the double BRDFs.
#ifndef FCOMB_COOK_TORRANCE_GLSL
#define FCOMB_COOK_TORRANCE_GLSL
#include "lobe.glsl"

// Renderer model id (a BRDF, not a lobe of c alone: not in fcomb::Model or lobe.glsl; fcomb conform runs it as
// the variant cook_torrance with its own kernel; its row is in host/models/catalogue.hpp).
#define FCOMB_MODEL_COOK_TORRANCE 20

// Filament's MIN_N_DOT_V: N.V, N.L and V.H in denominators are at least this, so grazing angles stay finite.
#define FCOMB_MIN_BRDF_COSINE 1e-4

// x > lo ? min(x, 1) : lo. NaN gives lo (the comparison is false), unlike clamp(), whose NaN result is undefined.
// Cost: 1 cmp, 1 min, 1 select.
float fcomb_brdf_cosine_floor(float x, float lo) {
  return x > lo ? min(x, 1.0) : lo;
}

// Beckmann distribution (Beckmann & Spizzichino 1963; as in Cook & Torrance, ACM TOG 1(1), 1982):
//   D = exp(-tan^2(theta_h) / alpha^2) / (pi alpha^2 cos^4(theta_h)),  cos(theta_h) = N.H,
// normalised (integral of D cos(theta_h) over the hemisphere = 1). alpha2 = alpha^2; alpha^2 = 2 / (n + 2) matches
// Blinn-Phong's shininess n (host/models/roughness_mapping.hpp).
// Domain: any NoH (<= 0 or NaN gives 0, > 1 is clamped to 1), alpha2 in [2e-4, 2] (n in [0, 10000]). tan^2 is
// (1 - c)(1 + c) / c^2: 1 - c is exact for c >= 0.5, so no cancellation at the peak; an exponent below -87 (float's
// exp underflow, c^2 = 0 included) returns 0, so c^4 never divides 0 by 0.
// Error against the double formula (Vulkan precision rules: division 2.5 ULP, exp (3 + 2|e|) ULP): relative
// <= (10 + 8|e|) ULP with e = tan^2 / alpha^2 the exponent; 1.1e-5 where D has fallen to e^-10 of its peak.
// Cost: 1 cmp, 1 min, 1 select, 2 add, 5 mul, 1 div, 1 cmp, 1 exp, 1 div, 1 select. fp16: no (alpha2 down to 2e-4
// and D up to 1600 leave fp16 little headroom).
float fcomb_d_beckmann(float NoH, float alpha2) {
  float c = fcomb_clamp_cosine(NoH);
  float c2 = c * c;
  float e = -(1.0 - c) * (1.0 + c) / (c2 * alpha2);
  return e > -87.0 ? exp(e) / (3.14159265358979 * alpha2 * c2 * c2) : 0.0;
}

// Schlick's Fresnel (C. Schlick, "An Inexpensive BRDF Model for Physically-based Rendering", CGF 13(3), 1994):
//   F = F0 + (1 - F0) (1 - V.H)^5.
// Domain: any VoH (clamped to [0, 1]; NaN counts as 0, F = 1), f0 in [0, 1] (0.04: dielectric, IOR 1.5). F(1) = F0.
// Error against the double formula: <= 4 ULP of 1 absolute (1 - c exact for c >= 0.5; 3 mul, 1 fma).
// Cost: 1 cmp, 1 min, 1 select, 2 add, 4 mul. fp16: yes in principle (no version here).
float fcomb_f_schlick(float VoH, float f0) {
  float m = 1.0 - fcomb_clamp_cosine(VoH);
  float m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
}

// Cook-Torrance geometric attenuation (Cook & Torrance 1982, after Blinn 1977's V-grooves):
//   G = min(1, 2 (N.H)(N.V) / (V.H), 2 (N.H)(N.L) / (V.H)).
// Domain: any cosines (N.H, N.V, N.L clamped to [0, 1], NaN as 0; V.H at least FCOMB_MIN_BRDF_COSINE). Result in
// [0, 1], symmetric in N.L and N.V. Error: <= 4.5 ULP relative (1 mul, 1 div, 1 mul).
// Cost: 3 clamps (3 cmp, 3 min, 3 select), 1 floor (1 cmp, 1 min, 1 select), 3 mul, 1 div, 2 min. fp16: yes in
// principle.
float fcomb_g_cook_torrance(float NoH, float NoV, float NoL, float VoH) {
  float k = 2.0 * fcomb_clamp_cosine(NoH) / fcomb_brdf_cosine_floor(VoH, FCOMB_MIN_BRDF_COSINE);
  return min(1.0, k * min(fcomb_clamp_cosine(NoV), fcomb_clamp_cosine(NoL)));
}

// Cook-Torrance specular BRDF, microfacet form (Cook & Torrance 1982 with the 4 of Walter et al. 2007):
//   f = D F G / (4 (N.L)(N.V))  [1/sr; multiply by N.L for reflected radiance per unit irradiance].
// The paper prints D F G / (4 pi (L.N)) (no 1/(N.V), an extra 1/pi: not reciprocal); fcomb implements the
// microfacet form (host/models/cook_torrance.hpp says why).
// Domain: NoL <= 0 or NaN gives 0 (light below the horizon); NoV and NoL in the denominator are at least
// FCOMB_MIN_BRDF_COSINE (finite at grazing: G <= 2 (N.H)(N.V)/(V.H) cancels 1/(N.V)); alpha2, f0 as above.
// Error against cook_torrance(): relative <= (22 + 8|e|) ULP, e the Beckmann exponent (the three terms' bounds,
// 2 mul, 1 div); the render test measures it through whole images (tests/render/pbr_render_test.cpp).
// Cost: D + F + G + 2 floors + 4 mul + 1 div + 1 cmp + 1 select (~ 40 ALU, 1 exp, 3 div).
float fcomb_cook_torrance(float NoL, float NoV, float NoH, float VoH, float alpha2, float f0) {
  if (!(NoL > 0.0)) return 0.0;
  float nl = fcomb_brdf_cosine_floor(NoL, FCOMB_MIN_BRDF_COSINE);
  float nv = fcomb_brdf_cosine_floor(NoV, FCOMB_MIN_BRDF_COSINE);
  float d = fcomb_d_beckmann(NoH, alpha2);
  float f = fcomb_f_schlick(VoH, f0);
  float g = fcomb_g_cook_torrance(NoH, nv, nl, VoH);
  return d * f * g / (4.0 * nl * nv);
}

#endif  // FCOMB_COOK_TORRANCE_GLSL
