// fcomb's fast pow (shaders/include/fcomb/fast_pow.glsl, host/models/fast_pow.hpp): its error against c^n over
// n in [1, 10000] (dense, real n), the float32 arithmetic against the double formula, and the properties the GLSL
// header claims (continuous, monotone, exact at the ends). The float32 mirror below is the shader's arithmetic
// operation for operation, bit operations included, with every multiply and add rounded on its own (this file is
// compiled with -ffp-contract=off); glslc fuses some of them into fma, which rounds less, and the conformance
// tolerance (fast_pow_bound) is derived for the unfused sequence, so it covers both.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "models/catalogue.hpp"
#include "models/fast_pow.hpp"
#include "models/model.hpp"

namespace {

using fcomb::fast_pow;
namespace k = fcomb::fast_pow_constants;

constexpr double kTarget = 2e-6;  // fcomb's float32 target for every model against its own double formula

float clamp_cosine(float c) { return c > 0.0f ? std::fmin(c, 1.0f) : 0.0f; }

// fcomb_fast_pow_log2, fcomb_fast_pow_exp2, fcomb_fast_pow, in float32.
float log2_f32(float c) {
  const int32_t bits = std::bit_cast<int32_t>(c);
  const int32_t e = (bits - 0x3F3504F3) >> 23;
  const float x =
      std::bit_cast<float>(static_cast<int32_t>(bits - static_cast<int32_t>(static_cast<uint32_t>(e) << 23))) - 1.0f;
  const float p0 = static_cast<float>(k::kLog2P[0]), p1 = static_cast<float>(k::kLog2P[1]),
              p2 = static_cast<float>(k::kLog2P[2]), p3 = static_cast<float>(k::kLog2P[3]);
  const float p = p0 + x * (p1 + x * (p2 + x * p3));
  return static_cast<float>(e) + x * p;
}
float exp2_f32(float y) {
  y = std::fmax(y, -127.0f);
  const float i = std::floor(y), f = y - i;
  const float q1 = static_cast<float>(k::kExp2Q[0]), q2 = static_cast<float>(k::kExp2Q[1]),
              q3 = static_cast<float>(k::kExp2Q[2]);
  const float q = 1.0f + f * (q1 + f * (q2 + f * q3));
  const uint32_t shifted = static_cast<uint32_t>(static_cast<int32_t>(i)) << 23;
  return std::bit_cast<float>(std::bit_cast<uint32_t>(q) + shifted);
}
float fast_pow_f32(float c, float n) { return exp2_f32(n * log2_f32(clamp_cosine(c))); }

std::vector<float> cosines() {
  std::vector<float> c;
  for (int i = 0; i <= 20000; ++i) c.push_back(static_cast<float>(i) / 20000.0f);
  for (int j = 0; j <= 4000; ++j) c.push_back(static_cast<float>(1.0 - std::pow(10.0, -7.5 + 6.5 * j / 4000.0)));
  for (int kk = 1; kk <= 64; ++kk) c.push_back(std::nextafter(1.0f, 0.0f) - static_cast<float>(kk) * 0x1p-24f);
  // both sides of the mantissa split (sqrt(1/2) 2^e) and of the exponent steps
  for (float s : {0x1.6a09e6p-1f, 0x1.6a09e6p-2f, 0x1.6a09e6p-3f, 0.5f, 0.25f}) {
    for (int d = -8; d <= 8; ++d) c.push_back(std::bit_cast<float>(std::bit_cast<int32_t>(s) + d));
  }
  return c;
}

std::vector<double> shininesses() {
  std::vector<double> n;
  for (int i = 0; i <= 1000; ++i) n.push_back(static_cast<float>(std::pow(10000.0, i / 1000.0)));  // dense, real n
  for (int i = 1; i <= 64; ++i) n.push_back(i);
  n.push_back(10000.0);
  return n;
}

// Against c^n at the same (float) c: the lobe's own error, for every n at once.
TEST(FastPow, ErrorAgainstPowHoldsForEveryShininess) {
  double worst = 0.0, at = 0.0;
  const auto cs = cosines();
  for (double n : shininesses()) {
    for (float c : cs) {
      const double e = std::fabs(fast_pow(c, n) - std::pow(static_cast<double>(c), n));
      if (e > worst) worst = e, at = n;
    }
  }
  std::printf("max |fast_pow - c^n| over n in [1, 10000]: %.4g (at n = %.4g); a-priori bound %.4g\n", worst, at,
              fcomb::kFastPowBound);
  EXPECT_LE(worst, fcomb::kFastPowMaxError);
  EXPECT_GE(worst, 0.9 * fcomb::kFastPowMaxError);  // the published figure is the measured one, not a loose cap
  EXPECT_LE(fcomb::kFastPowMaxError, fcomb::kFastPowBound);
  // ModelInstance evaluates the same formula.
  EXPECT_EQ(fcomb::ModelInstance(fcomb::Model::fast_pow, 80.0)(0.97), fast_pow(0.97, 80.0));
}

// The shader's float32 arithmetic (bit operations included) against the double formula: fcomb's 2e-6 target.
TEST(FastPow, Float32KeepsTheTarget) {
  double worst = 0.0;
  const auto cs = cosines();
  for (double n : shininesses()) {
    for (float c : cs) {
      const double e =
          std::fabs(static_cast<double>(fast_pow_f32(c, static_cast<float>(n))) - fast_pow(c, static_cast<float>(n)));
      worst = std::fmax(worst, e);
    }
  }
  std::printf("float32 against the double formula: %.3g\n", worst);
  EXPECT_LE(worst, kTarget);
}

TEST(FastPow, ExactAtTheEndsAndSaturates) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (float n : {1.0f, 1.5f, 80.0f, 10000.0f}) {
    EXPECT_EQ(fast_pow_f32(1.0f, n), 1.0f) << n;
    EXPECT_EQ(fast_pow_f32(1.5f, n), 1.0f) << n;
    EXPECT_EQ(fast_pow_f32(inf, n), 1.0f) << n;
    // c = 0: log2 gives -127, the product is floored at -127, whose exponent bits are 0: exactly 0, no denormal.
    for (float c : {0.0f, -0.0f, -0.5f, -inf, nan}) EXPECT_EQ(fast_pow_f32(c, n), 0.0f) << n << " c=" << c;
    EXPECT_EQ(fast_pow(1.0, n), 1.0);
    EXPECT_EQ(fast_pow(0.0, n), 0.0);
  }
  // n = 1 is the identity to the fits' error, exactly at powers of two (x = 0 there, f = 0).
  for (float c : {0.5f, 0.25f, 0x1p-20f}) EXPECT_EQ(fast_pow_f32(c, 1.0f), c);
  // Tiny normal c keeps its relative error; denormal c (an exponent field of 0) gives at most 2^-126.
  EXPECT_NEAR(fast_pow_f32(1e-30f, 1.0f), 1e-30f, 3e-4 * 1e-30);
  for (float c : {0x1p-126f, 0x1p-140f, 0x1.fffffep-127f}) EXPECT_LE(fast_pow_f32(c, 1.0f), 0x1p-126f) << c;
  for (float c : {0x1p-140f, 1e-30f}) EXPECT_EQ(fast_pow_f32(c, 10.0f), 0.0f) << c;
}

// The a-priori bound comes from the committed constants: the log2 fit's relative error and the exp2 fit's,
// measured here on dense grids, are under the figures kFastPowBound is made of (4.87e-4, 1.04e-4), and within
// 2 % of them (so the bound is the fits', not a loose cap).
TEST(FastPow, BoundIsTheCommittedFitsErrors) {
  using namespace fcomb;
  const double lo = kFastPowSplit - 1.0, hi = 2.0 * kFastPowSplit - 1.0;
  double log_rel = 0.0, exp_rel = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = lo + (hi - lo) * i / 200000.0;
    if (x == 0.0) continue;
    log_rel = std::max(log_rel, std::fabs(fast_pow_x_p(x) / std::log2(1.0 + x) - 1.0));
    const double f = i / 200000.0;
    exp_rel = std::max(exp_rel, std::fabs(fast_pow_q(f) / std::exp2(f) - 1.0));
  }
  std::printf("log2 fit: %.4g relative, exp2 fit: %.4g relative\n", log_rel, exp_rel);
  EXPECT_LE(log_rel, 4.87e-4);
  EXPECT_GE(log_rel, 0.98 * 4.87e-4);
  EXPECT_LE(exp_rel, 1.04e-4);
  EXPECT_GE(exp_rel, 0.98 * 1.04e-4);
  EXPECT_NEAR(kFastPowBound, 4.87e-4 / std::exp(1.0) + 1.04e-4, 1e-12);
}

// Denormal c: the double formula reads the float's bits as the shader does, so the two agree there too (to a
// thousandth of the underflow floor 2^-126, where the float result is itself a denormal).
TEST(FastPow, DenormalCosinesFollowTheShadersBits) {
  for (float c : {0x1p-140f, 0x1p-127f, 0x1.fffffcp-127f, 0x1p-149f}) {
    for (float n : {1.0f, 1.01f}) {
      EXPECT_NEAR(fast_pow_f32(c, n), fast_pow(c, n), 1e-3 * 0x1p-126)
          << c << " n=" << n;  // float32 denormals round to 2^-149
    }
  }
}

// Pinned ends: log2 is continuous where the exponent steps (m = sqrt(1/2) from above is m = sqrt 2 from below),
// and 2^f where floor(y) steps (q(1) = 2 q(0)), both to the float32 constants' rounding.
TEST(FastPow, ContinuousWhereTheSplitsStep) {
  using namespace fcomb;
  const double lo = kFastPowSplit - 1.0, hi = 2.0 * kFastPowSplit - 1.0;
  EXPECT_NEAR(fast_pow_x_p(hi) - 1.0, fast_pow_x_p(lo), 1e-7);  // log2 m at 2 split, less 1, equals log2 m at split
  EXPECT_NEAR(fast_pow_q(1.0), 2.0, 1e-7);
}

// Monotone in c: over consecutive float cosines, in the double formula and in float32 (up to 1 ULP of rounding).
TEST(FastPow, MonotoneInTheCosine) {
  for (double n : {1.0, 3.7, 80.0, 1000.0, 10000.0}) {
    double prev = 0.0;
    float prev32 = 0.0f;
    int drops32 = 0;
    for (float c = 0.001f; c < 1.0f; c = std::nextafter(c, 2.0f) + c * 1e-5f) {
      const double v = fast_pow(c, n);
      EXPECT_GE(v, prev * (1.0 - 1e-12)) << "n=" << n << " c=" << c;
      prev = v;
      const float v32 = fast_pow_f32(c, static_cast<float>(n));
      if (v32 < prev32 && prev32 - v32 > 2.0f * std::fabs(std::nextafter(prev32, 0.0f) - prev32)) ++drops32;
      prev32 = std::fmax(prev32, v32);
    }
    EXPECT_EQ(drops32, 0) << "n=" << n;
  }
}

TEST(FastPow, IsACatalogueRowWithoutCoefficients) {
  const auto& e = fcomb::catalogue_entry(fcomb::Model::fast_pow);
  EXPECT_EQ(e.name, "fast_pow");
  EXPECT_EQ(e.sources, 0u);
  EXPECT_TRUE(e.has(fcomb::kConform) && e.has(fcomb::kBench) && e.has(fcomb::kRender));
}

}  // namespace
