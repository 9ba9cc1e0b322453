// F_KUB: the cubic A c^3 + B c^2 + C c through (0, 0), (L, G), (R, Q), (1, 1), with R = Q^(1/n), L = G^(1/n)
// the points where c^n = Q and G; Q = 0.5, G = 1/18 (paper sec. 2, after its ref. 11).
#pragma once

#include "coeff_source.hpp"
#include "cubic.hpp"

namespace fcomb {

inline constexpr double kFkubQ = 0.5;
inline constexpr double kFkubG = 1.0 / 18.0;

// Sources: exact, paper_closed_form (n in [1, 10000]). paper_fit throws DomainError: the paper fits only F_KUB2.
CubicCoefficients f_kub_coefficients(double n, CoeffSource source);

// The model: cubic_lobe (c clamped, zero past the tail, result in [0, 1]).
inline double f_kub(double c, const CubicCoefficients& k) { return cubic_lobe(k, c); }

}  // namespace fcomb
