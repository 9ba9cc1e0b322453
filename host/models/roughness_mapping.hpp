// From Blinn-Phong's shininess n to the physically based models' roughness parameters, and how well the result
// matches the lobe c^n (c = N.H).
//
// Beckmann: alpha^2 = 2 / (n + 2) (Walter, Marschner, Li, Torrance, "Microfacet Models for Refraction through Rough
// Surfaces", EGSR 2007, sec. 5.2; the inverse n = 2 / alpha^2 - 2). It makes the normalised Blinn-Phong distribution
// (n + 2) / (2 pi) c^n and Beckmann's D agree at the peak exactly (D(1) = 1 / (pi alpha^2) = (n + 2) / (2 pi)); in
// shape, with x = 1 - c, ln(D(c)/D(1)) - ln(c^n) = 2 x - (n + 1) x^2 + O(n x^3), so inside the lobe (x ~ 1/n) the
// relative shape error is O(1/n): (2 ln 2 - ln^2 2) / n = 0.906 / n at the half-width point (measured in
// tests/pbr_test.cpp with beckmann_lobe_match below).
//
// ABC (Löw et al. 2012, low_abc.hpp): C is a free parameter, default 2, which gives S the Trowbridge-Reitz (GGX)
// tail: GGX's D ~ 1 / (1 + (1/alpha^2 - 1)(1 - c^2))^2 and 1 - c^2 ~ 2 (1 - c) near the peak. B is then fixed by
// matching the half-width: S(c)/S(1) = 1/2 exactly where c^n = 1/2, i.e. at x_h = 1 - 2^(-1/n):
//   squared (x = 1 - c):        (1 + B x_h)^C = 2        ->  B = (2^(1/C) - 1) / x_h
//   linear (x = sqrt(1 - c)):   (1 + B sqrt(x_h))^C = 2  ->  B = (2^(1/C) - 1) / sqrt(x_h)
// and A normalises S (abc_normalization). The half-width match is chosen over least squares because it pins the
// visible size of the highlight, which is what a user comparing the models looks at; the price is a heavier tail
// than c^n for small C (measured: abc_lobe_match).
#pragma once

#include "cook_torrance.hpp"
#include "low_abc.hpp"

namespace fcomb {

inline constexpr double kDefaultAbcC = 2.0;

// n in [kMinShininess, kMaxShininess] (DomainError otherwise).
double beckmann_alpha2_from_shininess(double n);
// alpha^2 in (0, 2] (n >= 0); DomainError otherwise.
double shininess_from_beckmann_alpha2(double alpha2);

CookTorranceParams cook_torrance_from_shininess(double n, double f0 = kDefaultF0);
// B from the half-width match above, A normalising; C > 0 finite.
AbcParams low_abc_from_shininess(double n, double c = kDefaultAbcC, double f0 = kDefaultF0,
                                 AbcArgument argument = AbcArgument::squared);

// How a distribution's shape D(c)/D(1) compares with c^n over c in [0, 1] (dense grid, uniform in c plus points
// crowded into the lobe):
struct LobeMatch {
  double max_abs = 0.0;           // max |D(c)/D(1) - c^n|
  double rel_at_half = 0.0;       // (D/D(1) - c^n) / c^n where c^n = 1/2 (the half-width point)
  double rel_at_tenth = 0.0;      // same where c^n = 1/10
  double half_width_ratio = 0.0;  // (1 - c) where D/D(1) = 1/2, over (1 - c) where c^n = 1/2
};
LobeMatch beckmann_lobe_match(double n);
LobeMatch abc_lobe_match(double n, double c = kDefaultAbcC, AbcArgument argument = AbcArgument::squared);

}  // namespace fcomb
