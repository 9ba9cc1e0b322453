// F_PIECES: k minimax cubic pieces reach max abs error <= 1e-3 for every n with at most 5 pieces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gpu/pieces_params.hpp"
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
  const CubicPieces p = fit_cubic_pieces(80.0, 1.5e-4);
  EXPECT_EQ(p.k, kMaxPieces);
  EXPECT_GT(p.max_error, 1.5e-4);
}

// Asking for less than kMaxPieces can reach must not return a worse fit than asking for a reachable, looser target
// would: before the tail was placed for the unreachable case, 2e-4 at n = 80 gave 2.2e-4, above what 3e-4 gives.
TEST(Pieces, AnUnreachableTargetGetsNoWorseFitThanAReachableOne) {
  for (double n : {5.0, 16.0, 80.0, 256.0, 1000.0, 10000.0}) {
    for (double tight : {2e-4, 1.5e-4, 1e-4}) {
      const CubicPieces best = fit_cubic_pieces(n, tight);
      if (best.max_error <= tight) continue;  // reachable at this n: the target itself holds it
      EXPECT_EQ(best.k, kMaxPieces) << n;
      for (double looser = tight * 1.1; looser <= 1e-3; looser *= 1.1) {
        const CubicPieces p = fit_cubic_pieces(n, looser);
        // 0.1 % slack: the search places the tail to that precision, not exactly at the optimum.
        EXPECT_LE(best.max_error, p.max_error * 1.001) << "n=" << n << " target " << tight << " vs " << looser;
      }
    }
  }
}

// The README's k-pieces table (target 1e-3): pieces used and max |F - c^n| per n, to the printed two digits.
TEST(Pieces, TheReadmeTableAtTheDefaultTarget) {
  struct Row {
    double n;
    int k;
    double max_error;
  };
  for (const Row& r : {Row{5, 2, 7.3e-4}, Row{16, 4, 6.5e-4}, Row{80, 5, 6.9e-4}, Row{256, 5, 7.9e-4},
                       Row{1000, 5, 8.3e-4}, Row{10000, 5, 8.4e-4}}) {
    const CubicPieces p = fit_cubic_pieces(r.n, 1e-3);
    EXPECT_EQ(p.k, r.k) << r.n;
    EXPECT_NEAR(p.max_error, r.max_error, 0.05e-4) << r.n;
  }
  // At n = 80 (README): 5e-4 needs 6 pieces, 3e-4 needs 8 (and gets 2.2e-4); 2e-4 is reached only by moving the
  // tail in (1.98e-4); 1.5e-4 is out of reach and returns that same best fit.
  EXPECT_EQ(fit_cubic_pieces(80.0, 5e-4).k, 6);
  const CubicPieces p3 = fit_cubic_pieces(80.0, 3e-4), p2 = fit_cubic_pieces(80.0, 2e-4);
  const CubicPieces p15 = fit_cubic_pieces(80.0, 1.5e-4);
  EXPECT_EQ(p3.k, 8);
  EXPECT_NEAR(p3.max_error, 2.2e-4, 0.05e-4);
  EXPECT_EQ(p2.k, 8);
  EXPECT_NEAR(p2.max_error, 1.98e-4, 0.005e-4);
  EXPECT_NEAR(p15.max_error, 1.98e-4, 0.005e-4);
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

// The pieces meet within twice the max error: both are within it of c^n at the shared u. A fit that put a piece
// in the wrong place (or a wrong local t) would break this.
TEST(Pieces, JumpsBetweenPiecesAreWithinTwiceTheError) {
  for (double n = 1.0; n <= 10000.0; n *= 1.5) {
    const CubicPieces p = fit_cubic_pieces(n, 1e-3);
    EXPECT_LE(max_piece_jump(p), 2.0 * p.max_error) << n;
  }
}

TEST(PiecesParams, BlockHoldsTheFitRoundedToFloat) {
  const CubicPieces p = fit_cubic_pieces(80.0);
  const gpu::PiecesParams b = gpu::pieces_params(p);
  EXPECT_EQ(b.shape[0], 80.0f);
  EXPECT_EQ(b.shape[1], static_cast<float>(p.u_tail));
  EXPECT_EQ(b.shape[2], static_cast<float>(p.k / p.u_tail));
  EXPECT_EQ(b.shape[3], static_cast<float>(p.k));
  for (int i = 0; i < gpu::kMaxPieces; ++i) {
    for (int j = 0; j < 4; ++j) {
      const float want =
          i < p.k ? static_cast<float>(p.t_coeff[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]) : 0.0f;
      EXPECT_EQ(b.coeff[i][j], want) << i << " " << j;
    }
  }
}

// fcomb_f_pieces step by step in float (this file is compiled with -ffp-contract=off, so each operation rounds
// once, as the Vulkan rules allow), on the float block.
float shader_pieces(float c, const gpu::PiecesParams& b) {
  float u = b.shape[0] * (1.0f - c);
  u = u < 0.0f ? 0.0f : u;
  const float s = u * b.shape[2];
  const int i = std::clamp(static_cast<int>(std::min(s, 1e9f)), 0, static_cast<int>(b.shape[3]) - 1);
  const float t = s - static_cast<float>(i);
  const float* a = b.coeff[i];
  const float v = a[0] + t * (a[1] + t * (a[2] + t * a[3]));
  return u < b.shape[1] ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
}

// float32 evaluation is stable: the coefficients are O(1) for every n in [1, 10000], and the float shader code
// stays within 2e-6 of the double model at the same c, except within rounding of a piece boundary or the tail,
// where it may take the other side (then it must match that side instead).
TEST(PiecesParams, Float32EvaluationIsStableOverTheDomain) {
  double worst = 0.0, largest_coefficient = 0.0;
  for (double n = 1.0; n <= 10000.0; n *= 1.07) {
    const CubicPieces p = fit_cubic_pieces(n, 1e-3);
    const gpu::PiecesParams b = gpu::pieces_params(p);
    for (int i = 0; i < p.k; ++i) {
      for (double a : p.t_coeff[static_cast<std::size_t>(i)])
        largest_coefficient = std::max(largest_coefficient, std::abs(a));
    }
    const double nf = b.shape[0];
    for (int j = 0; j <= 20000; ++j) {
      const float c = static_cast<float>(1.0 - std::min(1.0, 1.2 * p.u_tail / nf) * j / 20000.0);
      const float gpu = shader_pieces(c, b);
      const double cd = c, u = nf * (1.0 - cd);
      double d = std::abs(gpu - cubic_pieces(cd, p));
      const double s = u * p.k / p.u_tail;
      const int near = static_cast<int>(std::lround(s));
      if (std::abs(s - near) < 1e-5 * std::max(1.0, s)) {
        // the neighbouring piece's value at the same s (or the cut, at s = k)
        for (int other : {near - 1, near}) {
          if (other < 0) continue;
          const double alt = other >= p.k ? 0.0 : std::clamp(cubic_piece(p, other, s - other), 0.0, 1.0);
          d = std::min(d, std::abs(gpu - alt));
        }
      }
      worst = std::max(worst, d);
    }
  }
  EXPECT_LE(largest_coefficient, 4.0);
  EXPECT_LE(worst, 2e-6);
  RecordProperty("float32_max_abs_vs_double", fmt::format("{:.3g}", worst));
  RecordProperty("largest_coefficient", fmt::format("{:.4g}", largest_coefficient));
}

}  // namespace
}  // namespace fcomb
