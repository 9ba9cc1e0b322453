// F_KUB2: the modified cubic A2 c^3 + B2 c^2 + C2 c through (0, 0), (L, G), (R, Q) and (cos E, 0.6), with
// cos E = exp(-0.511/n) (~ 0.6^(1/n)), Q = 0.125, G = 1/32 (paper sec. 3). Not constrained to reach 1 at c = 1.
#pragma once

#include <array>

#include "coeff_source.hpp"
#include "cubic.hpp"

namespace fcomb {

inline constexpr double kFkub2Q = 0.125;
inline constexpr double kFkub2G = 1.0 / 32.0;
inline constexpr double kFkub2JunctionLevel = 0.6;
inline constexpr double kFkub2JunctionExponent = 0.511;  // cos E = exp(-0.511 / n); ln 0.6 = -0.5108

// The paper's power-of-two fits as polynomials in n: coefficient of n^k at [k], for the piece n falls in
// (B2 changes at n = 32). Exposed so the GPU fits variant's rounding can be bounded term by term.
struct Fkub2FitPolynomials {
  std::array<double, 4> A2, B2, C2;
};
Fkub2FitPolynomials f_kub2_fit_polynomials(double n);

// Sources: exact and paper_closed_form for n in [1, 10000]; paper_fit for n in [5, 256] (else DomainError).
CubicCoefficients f_kub2_coefficients(double n, CoeffSource source);

// The model: cubic_lobe (c clamped, zero past the tail, result in [0, 1]).
inline double f_kub2(double c, const CubicCoefficients& k) { return cubic_lobe(k, c); }

}  // namespace fcomb
