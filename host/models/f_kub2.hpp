// F_KUB2: the modified cubic A2 c^3 + B2 c^2 + C2 c through (0, 0), (L, G), (R, Q) and (cos E, 0.6), with
// cos E = exp(-0.511/n) (~ 0.6^(1/n)), Q = 0.125, G = 1/32 (paper sec. 3). Not constrained to reach 1 at c = 1.
#pragma once

#include "coeff_source.hpp"
#include "cubic.hpp"

namespace fcomb {

inline constexpr double kFkub2Q = 0.125;
inline constexpr double kFkub2G = 1.0 / 32.0;
inline constexpr double kFkub2JunctionLevel = 0.6;
inline constexpr double kFkub2JunctionExponent = 0.511;  // cos E = exp(-0.511 / n); ln 0.6 = -0.5108

// Sources: exact and paper_closed_form for n in [1, 10000]; paper_fit for n in [5, 256] (else DomainError).
CubicCoefficients f_kub2_coefficients(double n, CoeffSource source);

// The model: cubic_lobe (c clamped, zero past the tail, result in [0, 1]).
inline double f_kub2(double c, const CubicCoefficients& k) { return cubic_lobe(k, c); }

}  // namespace fcomb
