// Float32 error of the ways Schlick's lobe can be written (shaders/bench/schlick_forms.glsl beside the library's
// fcomb/schlick.glsl), against the double formula, over n in [1, 10000] and cosines that include the hard ones
// next to 1. The benchmark times these spellings; this says which of them keep fcomb's 2e-6 float32 target.
// Compiled with -ffp-contract=off: each line rounds where the GLSL rounds (fma only where it is written).
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/schlick.hpp"

namespace {

constexpr double kTarget = 2e-6;  // fcomb's float32 target for every model against its own double formula

float clamp_cosine(float c) { return c > 0.0f ? std::fmin(c, 1.0f) : 0.0f; }

using Form = std::function<float(float, float)>;

// The GLSL functions, operation for operation. The library's (fcomb/schlick.glsl):
float library(float c, float n) {
  float t = 1.0f - c;
  t = t < 1.0f ? std::fmax(t, 0.0f) : 1.0f;
  const float c1 = 1.0f - t;
  return c1 / (n * t + c1);
}
float u_form(float c, float n) {  // the library's until issue 14
  c = clamp_cosine(c);
  const float u = n * (1.0f - c);
  return c / (u + c);
}
float printed(float c, float n) {
  c = clamp_cosine(c);
  return c / (n - n * c + c);
}
float n_form(float c, float n) {
  c = clamp_cosine(c);
  return c / (n + c * (1.0f - n));
}
float fma_form(float c, float n) {
  c = clamp_cosine(c);
  return c / std::fma(n, 1.0f - c, c);
}
float rcp_form(float c, float n) {
  c = clamp_cosine(c);
  return c * (1.0f / (n * (1.0f - c) + c));
}

float t_clamped(float c, float n) {
  const float t = std::fmin(std::fmax(1.0f - c, 0.0f), 1.0f);
  return (1.0f - t) / (n * t + (1.0f - t));
}

std::vector<float> cosines() {
  std::vector<float> c;
  for (int i = 0; i <= 4096; ++i) c.push_back(static_cast<float>(i) / 4096.0f);
  for (int k = 1; k <= 4096; k *= 2) c.push_back(1.0f - static_cast<float>(k) * 0x1p-24f);  // next to 1
  for (int k = 1; k <= 64; ++k) c.push_back(std::nextafter(1.0f, 0.0f) - static_cast<float>(k) * 0x1p-24f);
  c.push_back(0x1p-126f);
  return c;
}

std::vector<float> shininesses() {
  std::vector<float> n;
  for (int i = 0; i <= 2000; ++i) n.push_back(static_cast<float>(std::pow(10000.0, i / 2000.0)));  // dense, real n
  for (float k : {1.0f, 2.0f, 80.0f, 256.0f, 1000.0f, 9999.0f, 10000.0f}) n.push_back(k);
  return n;
}

double max_error(const Form& f, float n_min = 1.0f, float n_max = 10000.0f) {
  static const std::vector<float> cs = cosines();
  static const std::vector<float> ns = shininesses();
  double worst = 0.0;
  for (float n : ns) {
    if (n < n_min || n > n_max) continue;
    for (float c : cs) {
      const double exact = fcomb::schlick(static_cast<double>(c), static_cast<double>(n));
      worst = std::fmax(worst, std::fabs(static_cast<double>(f(c, n)) - exact));
    }
  }
  return worst;
}

TEST(SchlickForms, LibraryFormKeepsTheTarget) {
  const double e = max_error(library), before = max_error(u_form);
  std::printf("library (1 - t) / (n t + 1 - t): %.3g; u form c / (n (1 - c) + c): %.3g\n", e, before);
  EXPECT_LE(e, kTarget);
  EXPECT_LE(before, kTarget);
}

// Outside [0, 1] the t form saturates like fcomb_clamp_cosine: the peak above 1, nothing at or below 0 or for NaN.
TEST(SchlickForms, LibraryFormSaturates) {
  for (float n : {1.0f, 80.0f, 10000.0f}) {
    EXPECT_EQ(library(1.5f, n), 1.0f);
    EXPECT_EQ(library(std::numeric_limits<float>::infinity(), n), 1.0f);
    EXPECT_EQ(library(-0.5f, n), 0.0f);
    EXPECT_EQ(library(-std::numeric_limits<float>::infinity(), n), 0.0f);
    EXPECT_EQ(library(std::numeric_limits<float>::quiet_NaN(), n), 0.0f);
    EXPECT_EQ(library(0.0f, n), 0.0f);
    EXPECT_EQ(library(1.0f, n), 1.0f);
  }
}

TEST(SchlickForms, TClampedFormKeepsTheTarget) {
  const double e = max_error(t_clamped);
  std::printf("t clamped (1 - t) / (n t + 1 - t): %.3g\n", e);
  EXPECT_LE(e, kTarget);
}

TEST(SchlickForms, FmaAndReciprocalFormsKeepTheTarget) {
  const double fma_e = max_error(fma_form), rcp_e = max_error(rcp_form);
  std::printf("fma: %.3g, reciprocal: %.3g\n", fma_e, rcp_e);
  EXPECT_LE(fma_e, kTarget);
  EXPECT_LE(rcp_e, kTarget);
}

// n - n c and n + c (1 - n) cancel next to c = 1: the rounding of n c (half an ulp of n, n 2^-25) survives the
// subtraction whole, so the error grows with n and misses the target at high n — while staying fine at low n.
TEST(SchlickForms, PrintedFormsCancelAtHighShininess) {
  for (const auto& [name, form] : {std::pair<const char*, Form>{"printed", printed}, {"n_form", n_form}}) {
    const double low = max_error(form, 1.0f, 16.0f), high = max_error(form, 1000.0f, 10000.0f);
    std::printf("%s: n <= 16 %.3g, n >= 1000 %.3g\n", name, low, high);
    EXPECT_LE(low, kTarget) << name;
    EXPECT_GT(high, 10.0 * kTarget) << name;
  }
  // and the library's form does not, at the same n
  EXPECT_LE(max_error(library, 1000.0f, 10000.0f), kTarget);
}

}  // namespace
