// F_PIECES: k minimax cubic pieces reach max abs error <= 1e-3 for every n with at most 5 pieces.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "models/domain.hpp"
#include "models/f_pieces.hpp"

namespace fcomb {
namespace {

TEST(Pieces, ReachTheTargetOverTheWholeDomain) {
  int most = 0;
  for (double n = 1.0; n <= 10000.0; n *= 1.12) {
    const CubicPieces p = fit_cubic_pieces(n, 1e-3);
    EXPECT_LE(p.max_error, 1e-3) << n;
    most = std::max(most, p.k);
    // Independent check on c (not the fit's u grid), against pow itself.
    double worst = 0.0;
    for (int i = 0; i <= 5000; ++i) {
      const double c = 1.0 - std::min(1.0, 12.0 / n) * i / 5000.0;
      worst = std::max(worst, std::abs(cubic_pieces(c, p) - std::pow(c, n)));
    }
    EXPECT_LE(worst, 1e-3) << n;
  }
  EXPECT_LE(most, 5);
}

TEST(Pieces, TighterTargetsUseMorePieces) {
  EXPECT_LT(fit_cubic_pieces(80.0, 1e-2).k, fit_cubic_pieces(80.0, 1e-3).k);
  EXPECT_LE(fit_cubic_pieces(80.0, 3e-4).max_error, 3e-4);
  // Out of reach with kMaxPieces equal pieces: the best fit is returned and says so.
  const CubicPieces p = fit_cubic_pieces(80.0, 2e-4);
  EXPECT_EQ(p.k, kMaxPieces);
  EXPECT_GT(p.max_error, 2e-4);
}

TEST(Pieces, HardInputsAndDomain) {
  const CubicPieces p = fit_cubic_pieces(80.0);
  for (double c : {-1.0, 0.0, std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(cubic_pieces(c, p), 0.0) << c;
  }
  EXPECT_EQ(cubic_pieces(1.5, p), cubic_pieces(1.0, p));
  EXPECT_NEAR(cubic_pieces(1.0, p), 1.0, 1e-3);
  EXPECT_THROW(fit_cubic_pieces(0.5), DomainError);
  EXPECT_THROW(fit_cubic_pieces(80.0, 0.0), DomainError);
  EXPECT_THROW(fit_cubic_pieces(std::numeric_limits<double>::quiet_NaN()), DomainError);
}

}  // namespace
}  // namespace fcomb
