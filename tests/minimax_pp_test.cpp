// Per-pixel minimax F_COMB (issue 13): the shader's functions of n (host/models/f_comb_minimax_pp.hpp, the C++
// mirror of fcomb_f_comb_minimax_from_n) against c^n for every real n in [1, 10000], and float32 against double.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "models/domain.hpp"
#include "models/f_comb_minimax_pp.hpp"
#include "models/model.hpp"

namespace fcomb {
namespace {

double lobe(double u, double n) { return u < n ? std::exp(n * std::log1p(-u / n)) : 0.0; }

// n log-spaced in [1, 10000] (real, not integers), both ends and both sides of the segment split included.
std::vector<double> dense_n(int count) {
  std::vector<double> ns;
  for (int i = 0; i < count; ++i) ns.push_back(std::exp(std::log(10000.0) * i / (count - 1)));
  ns.back() = 10000.0;
  ns.push_back(std::nextafter(kMinimaxPpSplit, 0.0));
  ns.push_back(kMinimaxPpSplit);
  return ns;
}

// max |F - f| over u at one n: 3000 points on [0, min(n, 8)] (where the lobe is), 400 on the rest of [0, n], and
// both one-sided limits at the junction.
double max_error_at(double n) {
  const MinimaxPpLobe<double> l = minimax_pp_lobe(n);
  double e = 0.0;
  auto at = [&](double u) { e = std::max(e, std::abs(minimax_pp_u(u, l) - lobe(u, n))); };
  const double mid = std::min(n, 8.0);
  for (int i = 0; i <= 3000; ++i) at(mid * i / 3000);
  for (int i = 1; i <= 400; ++i) at(mid + (n - mid) * i / 400);
  at(l.head[2]);
  at(std::nextafter(l.head[2], 1e300));
  return e;
}

TEST(MinimaxPp, MeetsItsBoundForEveryRealN) {
  double worst = 0.0, worst_n = 0.0;
  for (double n : dense_n(20001)) {
    const double e = max_error_at(n);
    if (e > worst) worst = e, worst_n = n;
  }
  std::printf("per-pixel minimax F_COMB: max |F - c^n| = %.6f at n = %.6g (20003 n in [1, 10000])\n", worst, worst_n);
  EXPECT_LE(worst, kMinimaxPpMaxError);
  EXPECT_LE(worst, 0.006);  // issue 13's goal
}

TEST(MinimaxPp, Float32IsWithin2e6OfItsDoubleFormula) {
  double worst = 0.0;
  for (double nd : dense_n(4001)) {
    const float n = static_cast<float>(nd);
    const MinimaxPpLobe<float> lf = minimax_pp_lobe(n);
    const MinimaxPpLobe<double> ld = minimax_pp_lobe(static_cast<double>(n));
    const double mid = std::min<double>(n, 8.0);
    for (int i = 0; i <= 2000; ++i) {
      const float u = static_cast<float>(i <= 1600 ? mid * i / 1600 : mid + (n - mid) * (i - 1600) / 400);
      // Within rounding of the junction either side is right (the conformance run accepts both there).
      if (std::abs(u - ld.head[2]) <= 1e-5 * ld.head[2]) continue;
      worst = std::max(worst, std::abs(static_cast<double>(minimax_pp_u(u, lf)) - minimax_pp_u<double>(u, ld)));
    }
  }
  std::printf("per-pixel minimax F_COMB: float32 vs double formula: %.3g\n", worst);
  EXPECT_LE(worst, 2e-6);
}

TEST(MinimaxPp, ModelInstanceHoldsTheMirror) {
  for (double n : {1.0, 2.5, 3.0, 7.3, 80.0, 1234.5, 10000.0}) {
    const ModelInstance m(Model::f_comb_minimax, n, CoeffSource::per_pixel_fit);
    ASSERT_NE(m.minimax(), nullptr);
    EXPECT_LE(m.minimax()->max_error, kMinimaxPpMaxError) << n;
    const MinimaxPpLobe<double> l = minimax_pp_lobe(n);
    for (double c : {1.0, 0.999, 0.99, 0.9, 0.5, 0.1, 0.0}) {
      EXPECT_NEAR(m(c), minimax_pp_u(n * (1.0 - c), l), 1e-12) << n << " " << c;
    }
  }
  EXPECT_THROW(ModelInstance(Model::f_comb, 80.0, CoeffSource::per_pixel_fit), DomainError);
}

// The per-pixel block is a lobe in shape: peak 1 exactly, never above 1, 0 from u = n on -- but not monotone
// everywhere. Past the junction the falloff cubic can turn up again before u = n: for n in about [1.87, 3.25] it
// dips to (or through) its local minimum and rises towards c = 0, by up to 0.0040 at n ~ 2.32 (c ~ 1e-4, where
// c^n ~ 1e-9) and by up to 3.0e-4 for n >= 3. The rise is part of the error the bound already covers (<= 0.0053);
// this pins it as the largest rise above the running minimum over the whole lobe (not the step between
// neighbouring samples), and where it happens.
TEST(MinimaxPp, IsALobe) {
  double worst_rise = 0.0, worst_rise_high = 0.0, rising_from = 1e300, rising_to = 0.0;
  for (double n : dense_n(4001)) {
    const MinimaxPpLobe<double> l = minimax_pp_lobe(n);
    EXPECT_EQ(minimax_pp_u(0.0, l), 1.0);
    EXPECT_EQ(minimax_pp_u(n, l), 0.0);
    std::vector<double> us;
    for (int i = 0; i <= 8000; ++i) us.push_back(n * i / 8000);
    for (int k = 14; k <= 40; ++k) us.push_back(n * (1.0 - std::ldexp(1.0, -k)));  // towards c = 0
    std::sort(us.begin(), us.end());
    double running_min = 1.0, rise = 0.0;
    for (double u : us) {
      const double v = minimax_pp_u(u, l);
      EXPECT_LE(v, 1.0);
      if (u <= l.head[2]) continue;  // the junction's jump is F's own (~2E), not a rise of the falloff
      running_min = std::min(running_min, v);
      rise = std::max(rise, v - running_min);
    }
    double& worst = n < kMinimaxPpSplit ? worst_rise : worst_rise_high;
    worst = std::max(worst, rise);
    if (rise > 1e-5) rising_from = std::min(rising_from, n), rising_to = std::max(rising_to, n);
  }
  std::printf("largest rise above the running minimum: %.3g (n < 3), %.3g (n >= 3); above 1e-5 for n in [%.4g, %.4g]\n",
              worst_rise, worst_rise_high, rising_from, rising_to);
  EXPECT_LE(worst_rise, 0.0041);
  EXPECT_LE(worst_rise_high, 3.1e-4);
  EXPECT_GE(rising_from, 1.85);
  EXPECT_LE(rising_to, 3.27);
}

}  // namespace
}  // namespace fcomb
