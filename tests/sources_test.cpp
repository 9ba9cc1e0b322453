// Coefficient sources against the exact solve, and the paper's connect formulas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/source_distance.hpp"
#include "models/connect.hpp"
#include "models/f_comb.hpp"
#include "models/f_kub.hpp"
#include "models/f_kub2.hpp"
#include "models/f_kv.hpp"
#include "models/lobe_variable.hpp"

namespace fcomb {
namespace {

double max_coeff_diff(const CubicCoefficients& a, const CubicCoefficients& e) {
  const double scale = std::max({std::abs(e.A), std::abs(e.B), std::abs(e.C)});
  return std::max({std::abs(a.A - e.A), std::abs(a.B - e.B), std::abs(a.C - e.C)}) / scale;
}

// The printed closed forms are the exact solve; evaluated literally they lose digits as R, L -> 1, growing like
// n^3 (measured 6e-9 at n = 1000, 6.9e-6 at n = 10000, relative to the largest coefficient).
TEST(Sources, ClosedFormsEqualTheExactSolve) {
  for (double n = 1.0; n <= 10000.0; n *= 1.1) {
    const double bound = 1e-12 + 5e-17 * n * n * n;  // ~ eps n^3 / 4
    EXPECT_LE(max_coeff_diff(f_kub_coefficients(n, CoeffSource::paper_closed_form),
                             f_kub_coefficients(n, CoeffSource::exact)),
              bound)
        << n;
    EXPECT_LE(max_coeff_diff(f_kub2_coefficients(n, CoeffSource::paper_closed_form),
                             f_kub2_coefficients(n, CoeffSource::exact)),
              bound)
        << n;
  }
}

// The power-of-two fits: measured max 4.13e-2 coefficient distance, 2.62e-2 lobe distance, 0.075 tail shift in u
// (README, "Coefficient sources"). The bounds sit just above, so a regression in either fails.
TEST(Sources, PowerOfTwoFitsStayWithinTheirMeasuredDistance) {
  std::vector<double> ns;
  for (int n = 5; n <= 256; ++n) ns.push_back(n);
  double coeff = 0, func = 0, tail = 0;
  for (const auto& r : source_distances(ns)) {
    if (r.item != "f_kub2 paper_fit") continue;
    coeff = std::max(coeff, r.coeff_rel);
    func = std::max(func, r.function_abs);
    tail = std::max(tail, r.tail_shift_u);
  }
  EXPECT_LE(coeff, 0.045);
  EXPECT_GT(coeff, 0.035);  // they are fits, not identities
  EXPECT_LE(func, 0.028);
  EXPECT_LE(tail, 0.08);
}

TEST(Sources, ExactConnectIsARoot) {
  for (double n = 3.8; n <= 10000.0; n *= 1.05) {
    const auto k = f_kub2_coefficients(n, CoeffSource::exact);
    const auto u = connect_u_exact(k);
    ASSERT_TRUE(u.has_value()) << n;
    const double kv = (1.0 - *u / n) * (1.0 - kFkvSlope * *u);
    EXPECT_NEAR(kv, cubic_u_form(k, *u), 1e-12) << n;
    // At the paper's 0.6 level for large n; at small n the curves cross higher (0.73 at n = 5, 0.62 at n = 20).
    EXPECT_GT(kv, kFkub2JunctionLevel - 0.005) << n;
    EXPECT_LT(kv, 0.9) << n;
    if (n >= 50.0) {
      EXPECT_NEAR(kv, kFkub2JunctionLevel, 0.01) << n;
    }
  }
}

TEST(Sources, NoCrossingAtSmallNFallsBackToThe06Level) {
  for (double n : {1.0, 2.0, 3.0}) {
    const auto p = f_comb_parameters(n, CoeffSource::exact);
    EXPECT_TRUE(p.connect_fallback) << n;
    EXPECT_NEAR(p.u_connect, -n * std::expm1(-kFkub2JunctionExponent / n), 1e-15) << n;
  }
  EXPECT_FALSE(f_comb_parameters(5.0, CoeffSource::exact).connect_fallback);
}

// Finding: both printed "precise" formulas are the quadratic formula for F_KV = F_KUB2 with the paper's own
// fitted A2, B2, C2, not with the exact ones (n < 32 with the printed "·" read as "−").
TEST(Sources, PaperPreciseConnectIsTheRootWithFittedCoefficients) {
  for (int n = 5; n <= 256; ++n) {
    const auto fitted = connect_u_exact(f_kub2_coefficients(n, CoeffSource::paper_fit));
    ASSERT_TRUE(fitted.has_value()) << n;
    EXPECT_NEAR(connect_angle_paper_precise(n), angle_from_u(*fitted, n), 1e-9) << n;
  }
}

// Measured: precise differs from the exact root by up to 0.98 deg, simplified by up to 1.10 deg.
TEST(Sources, PaperConnectFormulasWithinMeasuredDistanceOfExact) {
  double precise = 0, simplified = 0;
  for (int n = 5; n <= 256; ++n) {
    const double exact = angle_from_u(*connect_u_exact(f_kub2_coefficients(n, CoeffSource::exact)), n);
    precise = std::max(precise, std::abs(connect_angle_paper_precise(n) - exact));
    simplified = std::max(simplified, std::abs(connect_angle_paper_simplified(n) - exact));
  }
  const double deg = std::numbers::pi / 180.0;
  EXPECT_LE(precise, 1.0 * deg);
  EXPECT_GT(precise, 0.9 * deg);
  EXPECT_LE(simplified, 1.15 * deg);
  EXPECT_GT(simplified, 1.0 * deg);
}

TEST(Sources, SimplifiedConnectMatchesTheNotesAnchors) {
  // shared/notes/paper-formulas.md: ~0.34 at n = 5, ~0.0625 at n = 256.
  EXPECT_NEAR(connect_angle_paper_simplified(5), 0.34, 0.001);
  EXPECT_NEAR(connect_angle_paper_simplified(256), 0.0625, 0.0001);
}

}  // namespace
}  // namespace fcomb
