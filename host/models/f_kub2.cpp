#include "f_kub2.hpp"

#include <cmath>

#include "domain.hpp"
#include "lobe_variable.hpp"

namespace fcomb {
namespace {

// The printed A2, B2, C2 (paper sec. 3), read as shared/notes/paper-formulas.md explains: the symbol E there is
// cos E = exp(-0.511/n), and "5E", "R5E", "L5E" are products 5 E, R 5 E, L 5 E (0.6 written as 3/5, hence the
// leading 0.2 and the factors 3 and 5). tests/paper_formulas_test.cpp checks this reading against the exact solve.
CubicCoefficients closed_form(double n) {
  const double Q = kFkub2Q, G = kFkub2G;
  const double R = std::pow(Q, 1.0 / n), L = std::pow(G, 1.0 / n);
  const double E = std::exp(-kFkub2JunctionExponent / n);
  const double E2 = E * E, E3 = E2 * E, L2 = L * L, L3 = L2 * L, R2 = R * R, R3 = R2 * R;
  const double den = L3 * (R * E2 - R2 * E) + L2 * (R3 * E - R * E3) - L * R2 * (R * E2 - E3);
  const double A2 = 0.2 * (L * R * (3 * R - 3 * L) + G * R * (5 * E2 - R * 5 * E) + L * Q * (L * 5 * E - 5 * E2)) / den;
  const double B2 =
      0.2 * (G * R * (R2 * 5 * E - 5 * E3) + L * R * (3 * L2 - 3 * R2) + Q * L * (5 * E3 - L2 * 5 * E)) / den;
  const double C2 =
      0.2 * (G * R * (R * 5 * E3 - R2 * 5 * E2) + L2 * Q * (L * 5 * E2 - 5 * E3) + L * R * (3 * L * R2 - 3 * L2 * R)) /
      den;
  return CubicCoefficients::from_paper_form(n, A2, B2, C2);
}

CubicCoefficients power_of_two_fit(double n) {
  const auto f = f_kub2_fit_polynomials(n);
  auto eval = [n](const std::array<double, 4>& k) { return ((k[3] * n + k[2]) * n + k[1]) * n + k[0]; };
  return CubicCoefficients::from_paper_form(n, eval(f.A2), eval(f.B2), eval(f.C2));
}

}  // namespace

// The printed "simplified" power-of-two polynomials in n ("obtained with MS Excel", paper sec. 3), verbatim.
// B2 is piecewise at n = 32. They are fits, not identities: tests/sources_test.cpp bounds their distance.
Fkub2FitPolynomials f_kub2_fit_polynomials(double n) {
  auto p = [](int k) { return std::ldexp(1.0, -k); };
  Fkub2FitPolynomials f;
  f.A2 = {p(7) + p(8) - p(11), p(3) + p(4) + p(7) + p(8), p(4) + p(6) + p(10) + p(11) + p(16), 0.0};
  if (n < 32.0) {
    f.B2 = {p(1) + 3 * p(3) - p(5) - p(9), p(3) - p(5) - p(9), -(p(3) + p(5) + p(9) + p(14)), -(p(16) - p(20))};
  } else {
    f.B2 = {p(1) + p(3) + p(5) - p(9), p(3) - p(7) - p(8) - p(10) - p(11), -(p(3) + p(5) + p(9) + p(10) + p(16)), 0.0};
  }
  f.C2 = {p(3) + p(4) - p(7) - p(9), -(p(2) + p(4) - p(10) - p(11)), p(4) + p(6) + p(10) + p(11), 0.0};
  return f;
}

CubicCoefficients f_kub2_coefficients(double n, CoeffSource source) {
  switch (source) {
    case CoeffSource::exact:
      require_shininess(n, kMinShininess, kMaxShininess, "F_KUB2 (exact)");
      return CubicCoefficients::through_nodes(
          n, {-n * std::expm1(-kFkub2JunctionExponent / n), u_at_level(kFkub2Q, n), u_at_level(kFkub2G, n), n},
          {kFkub2JunctionLevel, kFkub2Q, kFkub2G, 0.0});
    case CoeffSource::paper_closed_form:
      require_shininess(n, kMinShininess, kMaxShininess, "F_KUB2 (paper_closed_form)");
      return closed_form(n);
    case CoeffSource::paper_fit:
      require_shininess(n, kPaperFitMinN, kPaperFitMaxN, "F_KUB2 (paper_fit)");
      return power_of_two_fit(n);
    case CoeffSource::per_pixel_fit: break;
  }
  throw DomainError("F_KUB2: unknown coefficient source");
}

}  // namespace fcomb
