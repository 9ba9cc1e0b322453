// connect(n): the angle where F_COMB hands over from F_KV (epicenter) to F_KUB2 (falloff), paper sec. 3.
// Angles are in radians; shaders compare u = n (1 - c) against u_connect = 2 n sin^2(connect / 2).
#pragma once

#include <optional>

#include "cubic.hpp"

namespace fcomb {

// u of the root of F_KV = F_KUB2 (both unclipped) nearest the 0.6 level point u_E, for the given F_KUB2
// coefficients; std::nullopt when the two curves do not cross on (0, min(u_tail, 1/0.786, n)) (exact
// coefficients: n below about 3.7, see f_comb.hpp).
std::optional<double> connect_u_exact(const CubicCoefficients& kub2);

// The printed "precise" formula, n in [5, 256] (DomainError outside). For n >= 32 as printed; for n < 32 the
// print joins two fractions with a "·", which we read as "−" (the other root sign gives no real angle). Both are
// the quadratic formula for F_KV = F_KUB2 with decimal fits of A2, B2, C2: they equal the root computed with the
// paper's power-of-two fits to 1e-9 rad (tests/sources_test.cpp), not the root for exact coefficients.
double connect_angle_paper_precise(double n);

// The printed power-of-two polynomial (three pieces: n < 32, [32, 100), >= 100), n in [5, 256].
double connect_angle_paper_simplified(double n);

double connect_u_from_angle(double angle, double n);

}  // namespace fcomb
