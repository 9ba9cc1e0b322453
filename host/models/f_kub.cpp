#include "f_kub.hpp"

#include <cmath>

#include "domain.hpp"
#include "lobe_variable.hpp"

namespace fcomb {
namespace {

// The printed formulas (paper sec. 2), term for term; they share one denominator.
CubicCoefficients closed_form(double n) {
  const double Q = kFkubQ, G = kFkubG;
  const double R = std::pow(Q, 1.0 / n), L = std::pow(G, 1.0 / n);
  const double den = L * L * L * (R - R * R) + L * L * (R * R * R - R) - L * R * R * (R - 1.0);
  const double A = (L * R * (R - L) + G * R * (1.0 - R) + L * Q * (L - 1.0)) / den;
  const double B = (G * R * (R * R - 1.0) + L * R * (L * L - R * R) + Q * L * (1.0 - L * L)) / den;
  const double C = (G * R * (R - R * R) + L * L * Q * (L - 1.0) + L * R * (L * R * R - L * L * R)) / den;
  return CubicCoefficients::from_paper_form(n, A, B, C);
}

}  // namespace

CubicCoefficients f_kub_coefficients(double n, CoeffSource source) {
  require_shininess(n, kMinShininess, kMaxShininess, "F_KUB");
  switch (source) {
    case CoeffSource::exact:
      return CubicCoefficients::through_nodes(n, {0.0, u_at_level(kFkubQ, n), u_at_level(kFkubG, n), n},
                                              {1.0, kFkubQ, kFkubG, 0.0});
    case CoeffSource::paper_closed_form: return closed_form(n);
    case CoeffSource::paper_fit: break;
    case CoeffSource::per_pixel_fit: throw DomainError("F_KUB: per_pixel_fit exists only for the minimax F_COMB");
  }
  throw DomainError(
      "F_KUB: the paper gives no power-of-two fit for F_KUB (only for F_KUB2); use exact or paper_closed_form");
}

}  // namespace fcomb
