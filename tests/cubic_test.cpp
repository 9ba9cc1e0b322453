// The cubics: interpolation nodes, the two forms, the tail rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gpu/lobe_params.hpp"
#include "models/f_comb.hpp"
#include "models/model.hpp"
#include "models/f_kub.hpp"
#include "models/f_kub2.hpp"
#include "models/f_kv.hpp"
#include "models/lobe_variable.hpp"

namespace fcomb {
namespace {

std::vector<double> shininess_samples() {
  std::vector<double> ns;
  for (double n = 1.0; n <= 10000.0; n *= 1.07) ns.push_back(n);
  for (double n : {5.0, 31.999, 32.0, 36.0, 70.0, 80.0, 99.999, 100.0, 256.0, 257.0, 1000.0, 10000.0}) ns.push_back(n);
  return ns;
}

// The (0, 0) node: exact in the paper's form, which has no constant term; in the u form (u = n there) within
// the rounding of its terms, 8 eps sum |b_k| n^k.
void expect_zero_at_grazing(const CubicCoefficients& k) {
  EXPECT_EQ(cubic_paper_form(k, 0.0), 0.0);
  double terms = 0.0, un = 1.0;
  for (double b : k.b) {
    terms += std::abs(b) * un;
    un *= k.n;
  }
  EXPECT_NEAR(cubic_u_form(k, k.n), 0.0, 8.0 * 2.2e-16 * terms) << k.n;
}

TEST(Cubic, FkubPassesThroughItsNodes) {
  for (double n : shininess_samples()) {
    const auto k = f_kub_coefficients(n, CoeffSource::exact);
    EXPECT_NEAR(cubic_u_form(k, 0.0), 1.0, 1e-12) << n;
    EXPECT_NEAR(cubic_u_form(k, u_at_level(kFkubQ, n)), kFkubQ, 1e-12) << n;
    EXPECT_NEAR(cubic_u_form(k, u_at_level(kFkubG, n)), kFkubG, 1e-12) << n;
    expect_zero_at_grazing(k);
  }
}

TEST(Cubic, Fkub2PassesThroughItsNodes) {
  for (double n : shininess_samples()) {
    const auto k = f_kub2_coefficients(n, CoeffSource::exact);
    const double u_e = -n * std::expm1(-kFkub2JunctionExponent / n);
    EXPECT_NEAR(cubic_u_form(k, u_e), kFkub2JunctionLevel, 1e-12) << n;
    EXPECT_NEAR(cubic_u_form(k, u_at_level(kFkub2Q, n)), kFkub2Q, 1e-12) << n;
    EXPECT_NEAR(cubic_u_form(k, u_at_level(kFkub2G, n)), kFkub2G, 1e-12) << n;
    expect_zero_at_grazing(k);
  }
}

// The README's sentence on the c-form (and cubic.hpp's): the largest c-form coefficient is |B|, 3.6e5 at n = 1000
// and 3.6e7 at n = 10000 (F_KUB's; F_KUB2's is 1.6e5 and 1.6e7), while every b_k stays O(1): within [-2, 2] (1.8 at n
// ~ 1.1).
TEST(Cubic, CFormMagnitudesAreTheReadmes) {
  auto largest = [](const CubicCoefficients& k) { return std::max({std::abs(k.A), std::abs(k.B), std::abs(k.C)}); };
  const auto kub1000 = f_kub_coefficients(1000.0, CoeffSource::exact);
  const auto kub10000 = f_kub_coefficients(10000.0, CoeffSource::exact);
  EXPECT_EQ(largest(kub1000), std::abs(kub1000.B));
  EXPECT_NEAR(largest(kub1000), 3.6e5, 0.05e5);
  EXPECT_NEAR(largest(kub10000), 3.6e7, 0.05e7);
  EXPECT_NEAR(largest(f_kub2_coefficients(1000.0, CoeffSource::exact)), 1.6e5, 0.05e5);
  EXPECT_NEAR(largest(f_kub2_coefficients(10000.0, CoeffSource::exact)), 1.6e7, 0.05e7);
  for (double n : shininess_samples()) {
    for (const auto& k : {f_kub_coefficients(n, CoeffSource::exact), f_kub2_coefficients(n, CoeffSource::exact)}) {
      for (double b : k.b) EXPECT_LE(std::abs(b), 2.0) << n;
    }
  }
}

// The paper's c-form, evaluated in double, agrees with the u-form within its own rounding: about
// 4 eps (|A| + |B| + |C|), which is 1e-8 at n = 10000 (coefficients ~2e7).
TEST(Cubic, PaperFormEqualsStableForm) {
  for (double n : shininess_samples()) {
    for (const auto& k : {f_kub_coefficients(n, CoeffSource::exact), f_kub2_coefficients(n, CoeffSource::exact)}) {
      const double bound = 8.0 * 2.2e-16 * (std::abs(k.A) + std::abs(k.B) + std::abs(k.C)) + 1e-15;
      for (int i = 0; i <= 1000; ++i) {
        const double c = 1.0 - (std::min(n, 20.0) * i / 1000.0) / n;
        ASSERT_NEAR(cubic_paper_form(k, c), cubic_u_form(k, lobe_u(c, n)), bound) << "n=" << n << " c=" << c;
      }
    }
  }
}

// The tail point is a local minimum of the cubic (or its first zero) and the cut there is small: p(u_tail) <= G.
TEST(Cubic, TailIsTheFirstMinimumAndTheJumpIsBelowG) {
  for (double n : shininess_samples()) {
    for (auto [k, g] : {std::pair{f_kub_coefficients(n, CoeffSource::exact), kFkubG},
                        std::pair{f_kub2_coefficients(n, CoeffSource::exact), kFkub2G}}) {
      if (k.u_tail >= n) continue;  // monotone on all of [0, 1]: nothing cut
      const double h = 1e-4 * k.u_tail;
      const double at = cubic_u_form(k, k.u_tail);
      EXPECT_LE(at, cubic_u_form(k, k.u_tail - h)) << n;
      if (at > 1e-12) {
        EXPECT_LE(at, cubic_u_form(k, k.u_tail + h)) << n;  // a minimum ...
      } else {
        EXPECT_LT(cubic_u_form(k, k.u_tail + h), 0.0) << n;  // ... or the zero before it
      }
      EXPECT_GE(at, -1e-12) << n;
      EXPECT_LE(at, g + 1e-12) << n;
      // Monotone decreasing from the peak to the tail, except F_KUB2 below n = 1.5, which has a bump of a few
      // 1e-3 (interpolating 0.6 at u_E with the peak left free); the tail rule then still cuts at its minimum.
      if (n < 1.5) continue;
      double prev = cubic_u_form(k, 0.0);
      for (int i = 1; i <= 200; ++i) {
        const double v = cubic_u_form(k, k.u_tail * i / 200.0);
        ASSERT_LE(v, prev + 1e-15) << n;
        prev = v;
      }
      EXPECT_EQ(cubic_lobe(k, 1.0 - (k.u_tail * (1 + 1e-9)) / n), 0.0) << n;
    }
  }
}

// Without the tail rule F_KUB exceeds 1000 near c = 0.5 at n = 256 (the example); with it the lobe is 0.
TEST(Cubic, TailRuleRemovesTheBlowUp) {
  const auto k = f_kub_coefficients(256.0, CoeffSource::exact);
  EXPECT_GT(cubic_paper_form(k, 0.5), 1000.0);
  EXPECT_EQ(f_kub(0.5, k), 0.0);
}

}  // namespace
}  // namespace fcomb

namespace fcomb {
namespace {

// The float32 F_COMB shader clamps its result only at 0 (shaders/include/fcomb/f_comb.glsl). That is sound only if,
// before the tail cut, both of its sides stay <= 1: check it over the whole domain and every source.
TEST(Cubic, UnclampedShaderFormsStayInsideTheUnitRange) {
  constexpr double kMargin = -1e-12;
  auto check = [&](const CubicCoefficients& k, double u_from, const char* what) {
    double lo = 2.0, hi = -1.0;
    for (int i = 0; i < 4000; ++i) {
      const double u = u_from + (k.u_tail - u_from) * i / 4000.0;
      const double p = cubic_u_form(k, u);
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
    EXPECT_GE(lo, kMargin) << what << " n=" << k.n;
    EXPECT_LE(hi, 1.0 + 1e-9) << what << " n=" << k.n;  // b0 = 1 + O(1e-15) rounds to 1.0f
  };
  for (double n = 1.0; n <= 10000.0; n *= 1.01) {
    check(f_kub_coefficients(n, CoeffSource::exact), 0.0, "F_KUB exact");
    for (auto s : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
      if (s == CoeffSource::paper_fit && (n < 5.0 || n > 256.0)) continue;
      if (s != CoeffSource::exact && (n < 5.0 || n > 256.0)) continue;  // F_COMB's paper connect range
      const auto p = f_comb_parameters(n, s);
      check(p.kub2, p.u_connect, "F_COMB falloff");
      for (int i = 0; i <= 100; ++i) {  // the epicenter side: F_KV, in (0, 1]
        const double u = p.u_connect * i / 100.0, kv = (1.0 - u / n) * (1.0 - 0.786 * u);
        ASSERT_LE(kv, 1.0);
        ASSERT_GE(kv, kMargin) << n;
      }
    }
  }
}

// F_COMB's GPU form c q(u) (fcomb/f_comb.glsl) is its two cubics divided by c = 1 - u/n. That is exact only if
// both vanish at c = 0: check the division leaves no remainder beyond rounding, that c q(u) is the cubic, and
// that the block holds the quotients, for every source and n. A cubic that does not vanish there (the minimax
// F_COMB's tail) is refused by the remainder check, which is what keeps that model on the two-cubic select.
TEST(Cubic, FcombSidesAreCTimesAQuadratic) {
  for (double n = 1.0; n <= 10000.0; n *= 1.013) {
    for (auto src : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
      if (src != CoeffSource::exact && (n < 5.0 || n > 256.0)) continue;
      const ModelInstance m(Model::f_comb, n, src);
      const LobeShape& s = *m.shape();
      ASSERT_TRUE(s.c_factored);
      for (const auto* piece : {&s.head, &s.tail}) {
        const CQuotient d = c_quotient(*piece, n);
        double scale = 0.0;
        for (int k = 0; k < 4; ++k) scale += std::abs((*piece)[k]) * std::pow(s.u_tail, k);
        EXPECT_LE(std::abs(d.remainder) * std::pow(s.u_tail, 3), 1e-12 * scale) << "n=" << n;
        for (int i = 0; i <= 50; ++i) {
          const double u = s.u_tail * i / 50.0, c = 1.0 - u / n;
          EXPECT_NEAR(c * (d.q[0] + u * (d.q[1] + u * d.q[2])), lobe_polynomial(*piece, u), 1e-12 * scale);
        }
      }
      const CQuotient tail = c_quotient(s.tail, n);
      const gpu::LobeParams b = gpu::lobe_params(m);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(b.cubic[k], static_cast<float>(tail.q[k])) << k;
      EXPECT_EQ(b.cubic[3], 0.0f);
      EXPECT_EQ(b.epicenter[0], 1.0f);
      EXPECT_EQ(b.epicenter[1], static_cast<float>(-kFkvSlope));
      EXPECT_EQ(b.epicenter[2], 0.0f);
    }
  }
  const ModelInstance minimax(Model::f_comb_minimax, 80.0);
  EXPECT_FALSE(minimax.shape()->c_factored);
  EXPECT_GT(std::abs(c_quotient(minimax.shape()->tail, 80.0).remainder), 1e-9);
}

}  // namespace
}  // namespace fcomb
