// fcomb's lobes as the distribution term of a microfacet BRDF (the glTF 2.0 metallic-roughness material):
//   f = (1 - F) (1 - metallic) base / pi  +  F D V,   F0 = mix(0.04, base, metallic)
// with D the normalised lobe of any fcomb model (c^n replaced by the model's approximation), F Schlick's Fresnel and
// V the Smith visibility for a Beckmann distribution of the same width. The glTF 2.0 specification, Appendix B
// ("BRDF Implementation"), gives the structure and F0 = 0.04 for dielectrics; it uses GGX, which fcomb replaces by
// the Blinn-Phong family so the paper's lobes can stand in for c^n.
// Library GLSL: no #version, no bindings; Vulkan GLSL 450. Include with GL_GOOGLE_include_directive.
#ifndef FCOMB_MICROFACET_GLSL
#define FCOMB_MICROFACET_GLSL

#include "specular.glsl"

// (n + 2) / (2 pi): the factor that makes c^n a normalised distribution, i.e. the integral over the hemisphere
// of D(h) (N.h) is 1 (Blinn 1977; the normalisation as in Akenine-Möller et al., "Real-Time Rendering", 4th ed.,
// 9.8.1). Domain: n >= 0. Error: 2 roundings. Cost: 1 fma.
float fcomb_lobe_normalization(float n) {
  return n * 0.15915494309189535 + 0.3183098861837907;
}

// D(c) = (n + 2) / (2 pi) F(c), F the model's lobe; c = N.H. With F = c^n this is the normalised Blinn-Phong
// distribution; with an approximation its integral differs from 1 by the approximation's share (docs/rendering.md,
// "glTF shading": measured per model by tests/pbr_test.cpp). Domain: the model's (c clamped; n = lobe.shape.x).
// Error: the model's, times (n + 2) / (2 pi). Cost: the model's + 1 fma + 1 mul.
float fcomb_distribution(int model, float c, FcombLobe lobe) {
  return fcomb_lobe_normalization(lobe.shape.x) * fcomb_specular(model, c, lobe);
}

// Schlick's Fresnel: F0 + (1 - F0) (1 - VdotH)^5 (C. Schlick, "An Inexpensive BRDF Model for Physically-based
// Rendering", Computer Graphics Forum 13(3), 1994). Domain: VdotH in [0, 1] (clamped), F0 in [0, 1]. Error: it
// is Schlick's approximation of the Fresnel equations (not measured here); a few roundings in float. Cost: 1 clamp,
// 1 add, 3 mul, 1 fma (vec3).
vec3 fcomb_fresnel_schlick(vec3 f0, float VdotH) {
  float m = 1.0 - clamp(VdotH, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (vec3(1.0) - f0) * (m2 * m2 * m);
}

// Smith's G1 for the Beckmann distribution of Blinn-Phong exponent n, by Walter's rational fit of the exact
// 2 / (1 + erf(a) + exp(-a^2) / (a sqrt(pi))), a = 1 / (alpha tan(theta)) (B. Walter et al., "Microfacet Models for
// Refraction through Rough Surfaces", EGSR 2007, eq. 27; the fit is theirs, quoted as better than 0.35 %), with
// Beckmann's alpha^2 = 2 / (n + 2) for exponent n (ibid., eq. 33). Schlick's cheaper x / (x (1 - k) + k) is 0.45
// from the exact G1 at grazing angles for large n (tests/microfacet_test.cpp, GltfShading.G1FitsAgainstSmith), too
// far for a term that decides how grazing highlights look. Domain: NdotX in [0, 1] (clamped to [1e-4, 1]), n >= 0.
// Error: Walter's fit against the exact G1 (measured in the same test); float: a few roundings. Cost: 1 clamp,
// 1 fma, 1 inversesqrt, 3 mul, 2 fma, 1 div, 1 cmp, 1 select.
float fcomb_smith_g1_beckmann(float NdotX, float n) {
  float x = clamp(NdotX, 1e-4, 1.0);
  float a = x * inversesqrt(max(1.0 - x * x, 1e-12)) * sqrt(0.5 * n + 1.0);  // 1 / (alpha tan(theta))
  float g = (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a);
  return a < 1.6 ? g : 1.0;
}

// V = G2 / (4 N.L N.V) with Smith's separable G2 = G1(N.L) G1(N.V) (fcomb_smith_g1_beckmann). Domain: NdotL, NdotV
// in [0, 1] (clamped to at least 1e-4), n >= 0. Error: the G1 fit's, twice; float: a few roundings. Cost: two
// G1 + 2 max, 2 mul, 1 div (the N.V one is the same for every light and may be hoisted by the compiler).
float fcomb_visibility_beckmann(float NdotL, float NdotV, float n) {
  float l = max(NdotL, 1e-4);
  float v = max(NdotV, 1e-4);
  return fcomb_smith_g1_beckmann(l, n) * fcomb_smith_g1_beckmann(v, n) / (4.0 * l * v);
}

#endif  // FCOMB_MICROFACET_GLSL
