// Torrance-Sparrow / Cook-Torrance microfacet specular BRDF, the first physically based model the paper surveys
// (sec. 2): Beckmann distribution D, Schlick's Fresnel F, Cook-Torrance geometric attenuation G.
//   R. L. Cook, K. E. Torrance, "A Reflectance Model for Computer Graphics", ACM TOG 1(1), 7-24 (1982).
//   K. E. Torrance, E. M. Sparrow, "Theory for Off-Specular Reflection from Roughened Surfaces", JOSA 57(9) (1967).
//   P. Beckmann, A. Spizzichino, "The Scattering of Electromagnetic Waves from Rough Surfaces", Pergamon (1963).
//   C. Schlick, "An Inexpensive BRDF Model for Physically-based Rendering", CGF 13(3), 233-246 (1994).
//
// Variant implemented: the microfacet form f = D F G / (4 (N.L)(N.V)) (Cook & Torrance 1982 with the 4 of Walter
// et al. 2007, which makes a normalised D conserve energy). The paper prints DFG / (4 pi (L.N)) (after Montes &
// Urena 2012): that is the same D F G over a different denominator - it drops 1/(N.V) and adds 1/pi, so it is not
// reciprocal in L and V and is not the BRDF of a normalised D; `cook_torrance_paper_printed` keeps it for the
// record (= cook_torrance * (N.V) / pi), the renderer and the GLSL use the microfacet form.
//
// Every function here is the double-precision reference of the fcomb_ function of the same name in
// shaders/include/fcomb/cook_torrance.glsl. Angles: theta_h between N and H = normalize(L + V).
#pragma once

namespace fcomb {

// Filament's MIN_N_DOT_V: N.V (and N.L, V.H in denominators) is clamped to at least this, so grazing angles give
// finite values. With it the BRDF times N.L stays bounded: G <= 2 (N.H)(N.V)/(V.H) cancels the 1/(N.V).
inline constexpr double kMinBrdfCosine = 1e-4;
inline constexpr double kDefaultF0 = 0.04;  // dielectric with IOR 1.5: ((1.5 - 1) / (1.5 + 1))^2

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// The four cosines a microfacet BRDF needs. From vectors: N, L, V need not be unit (they are normalised);
// H = normalize(L + V), and L = -V (no half vector) gives n_dot_h = v_dot_h = 0.
struct BrdfCosines {
  double n_dot_l = 0.0;
  double n_dot_v = 0.0;
  double n_dot_h = 0.0;
  double v_dot_h = 0.0;
};
BrdfCosines brdf_cosines(const Vec3& n, const Vec3& l, const Vec3& v);

// Beckmann: D = exp(-tan^2(theta_h) / alpha^2) / (pi alpha^2 cos^4(theta_h)), normalised so that
// integral of D cos(theta_h) over the hemisphere = 1. Takes alpha^2 (the roughness squared; alpha^2 = 2 / (n + 2)
// matches Blinn-Phong's n, roughness_mapping.hpp). Domain: any n_dot_h (<= 0 or NaN gives 0, > 1 clamps to 1),
// alpha2 > 0 finite (DomainError otherwise). tan^2 is formed as (1 - c)(1 + c) / c^2: no cancellation near c = 1.
double d_beckmann(double n_dot_h, double alpha2);

// Schlick's Fresnel: F = F0 + (1 - F0) (1 - V.H)^5. Domain: any v_dot_h (clamped to [0, 1]; NaN counts as 0,
// F = 1), f0 in [0, 1] (DomainError otherwise). F(1) = F0 exactly, F(0) = 1, F in [F0, 1].
double f_schlick(double v_dot_h, double f0);

// Cook-Torrance geometric attenuation G = min(1, 2 (N.H)(N.V) / (V.H), 2 (N.H)(N.L) / (V.H)) (Blinn 1977's
// derivation for V-grooves). Cosines clamped to [0, 1], V.H to at least kMinBrdfCosine. Result in [0, 1];
// symmetric in N.L and N.V.
double g_cook_torrance(double n_dot_h, double n_dot_v, double n_dot_l, double v_dot_h);

struct CookTorranceParams {
  double alpha2 = 2.0 / 82.0;  // Beckmann alpha^2 (n = 80)
  double f0 = kDefaultF0;
};

// f = D F G / (4 (N.L)(N.V)) in 1/sr. N.L <= 0 (or NaN) gives 0 (light below the horizon); N.V is clamped to
// [kMinBrdfCosine, 1] (a viewer just below the shading horizon, from interpolated normals, still gets a finite
// value), N.L likewise in the denominator. Throws DomainError for bad parameters. Symmetric in L and V.
double cook_torrance(const BrdfCosines& k, const CookTorranceParams& p);
double cook_torrance(const Vec3& n, const Vec3& l, const Vec3& v, const CookTorranceParams& p);

// The paper's printed form D F G / (4 pi (L.N)), same clamps. Kept only so the difference is stated and tested.
double cook_torrance_paper_printed(const BrdfCosines& k, const CookTorranceParams& p);

}  // namespace fcomb
