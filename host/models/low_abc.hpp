// Löw et al.'s microfacet BRDF with the ABC-like distribution, the second physically based model the paper surveys
// (sec. 2): J. Löw, J. Kronander, A. Ynnerman, J. Unger, "BRDF Models for Accurate and Efficient Rendering of
// Glossy Surfaces", ACM TOG 31(1), article 9 (2012). Fresnel (Schlick) and G (Cook-Torrance) as in
// cook_torrance.hpp.
//
// The distribution. The paper prints the specular term as S(sqrt(1 - H.N)) F G / ((L.N)(N.V)) with S "the ABC-like
// distribution". Löw et al.'s ABC-like function is S(f) = A / (1 + B f^2)^C (Church's ABC with the exponent
// renamed), and their microfacet distribution is D(theta_h) = A / (1 + B (1 - cos theta_h))^C: that is S(f) at
// f = sqrt(1 - N.H), which is exactly what the paper prints. (The smooth-surface model's f is a distance between
// directions; for the half vector ||h - n|| = sqrt(2 (1 - N.H)), i.e. the same family with B doubled.) The
// original article was not available here. The distribution was cross-checked against an independent
// implementation that says it follows Löw et al. 2012: ALTA (Inria, MPL-2.0), plugin nonlinear_function_abc,
// which evaluates A / pow(1 + B (1 - cos theta_h), C) in its cos(theta_h) parametrisation — the `squared` form
// below. (That plugin's GLSL export writes pow(1 + B N.H, C) without the "1 -", which contradicts its own CPU
// code; fcomb follows the CPU code.)
//   AbcArgument::squared (default): S = A / (1 + B x)^C, x = 1 - N.H = f^2. Smooth at the peak like c^n; this is
//       what fcomb implements in the GLSL and the renderer.
//   AbcArgument::linear: the other literal reading, S = A / (1 + B f)^C with f = sqrt(1 - N.H) itself. It has a
//       cusp at the peak (slope in theta_h is nonzero at 0), so no (B, C) matches c^n's rounded top; kept on the
//       CPU only, for comparison (roughness_mapping.hpp measures both).
// A normalises S as a microfacet distribution (integral of S cos(theta_h) over the hemisphere = 1; abc_normalization),
// so S is comparable with Beckmann's D at the same n.
//
// The BRDF, per the paper's formula: f = S F G / ((N.L)(N.V)). With a normalised S this is 4x the Cook-Torrance form
// D F G / (4 (N.L)(N.V)) (Löw et al. fold constants into A). fcomb keeps the paper's denominator here and lets the
// renderer's scale absorb the constant (host/shading/shading_model.hpp).
#pragma once

#include "cook_torrance.hpp"

namespace fcomb {

enum class AbcArgument { squared, linear };

struct AbcParams {
  double a = 1.0;  // amplitude; abc_normalization(b, c, argument) makes S a normalised distribution
  double b = 1.0;  // > 0: width (larger is narrower)
  double c = 2.0;  // > 0: tail exponent
  double f0 = kDefaultF0;
  AbcArgument argument = AbcArgument::squared;
};

// S(N.H) = A / (1 + B x)^C, x = 1 - N.H (squared) or sqrt(1 - N.H) (linear). Domain: any n_dot_h (clamped to
// [0, 1]: <= 0 or NaN is x = 1, beyond the hemisphere the caller's N.L test cuts it); a, b, c > 0 finite
// (DomainError otherwise). S(1) = A; decreasing in x; in (0, A].
double s_abc(double n_dot_h, const AbcParams& p);

// A such that 2 pi integral_0^1 S(c) c dc = 1. Squared: closed form in log1p/expm1 for b >= 0.05, Gauss-Legendre
// quadrature below (where the closed form cancels); linear: quadrature in y = sqrt(1 - c).
double abc_normalization(double b, double c, AbcArgument argument = AbcArgument::squared);

// f = S F G / ((N.L)(N.V)), 1/sr, with the clamps of cook_torrance (N.L <= 0 gives 0; N.L, N.V at least
// kMinBrdfCosine in the denominator). Symmetric in L and V.
double low_abc(const BrdfCosines& k, const AbcParams& p);
double low_abc(const Vec3& n, const Vec3& l, const Vec3& v, const AbcParams& p);

}  // namespace fcomb
