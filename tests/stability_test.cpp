// Why the shaders use the u-form: the paper's c-form in float32 cancels catastrophically near c = 1.
// Float32 arithmetic on the CPU (this file is built with -ffp-contract=off, so no fused steps) stands in for a
// GPU's; `fcomb conform` measures the real thing on the device.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "models/f_comb.hpp"
#include "models/f_kub.hpp"
#include "models/f_kub2.hpp"
#include "models/lobe_variable.hpp"

namespace fcomb {
namespace {

struct Errors {
  double c_form = 0.0, u_form = 0.0;
};

Errors float32_errors(const CubicCoefficients& k) {
  Errors e;
  const float A = static_cast<float>(k.A), B = static_cast<float>(k.B), C = static_cast<float>(k.C);
  const float b0 = static_cast<float>(k.b[0]), b1 = static_cast<float>(k.b[1]), b2 = static_cast<float>(k.b[2]),
              b3 = static_cast<float>(k.b[3]), n = static_cast<float>(k.n);
  for (int i = 0; i <= 4000; ++i) {
    const float c = static_cast<float>(1.0 - (k.u_tail * i / 4000.0) / k.n);
    const double exact = cubic_u_form(k, lobe_u(static_cast<double>(c), k.n));
    const float pc = ((A * c + B) * c + C) * c;
    const float u = n * (1.0f - c);
    const float pu = b0 + u * (b1 + u * (b2 + u * b3));
    e.c_form = std::max(e.c_form, std::abs(pc - exact));
    e.u_form = std::max(e.u_form, std::abs(pu - exact));
  }
  return e;
}

TEST(Stability, CFormLosesPrecisionAndUFormDoesNot) {
  // n = 1000: the example (coefficients ~1e5; "plain Horner in c loses about 1e-2").
  const Errors kub = float32_errors(f_kub_coefficients(1000.0, CoeffSource::exact));
  const Errors kub2 = float32_errors(f_kub2_coefficients(1000.0, CoeffSource::exact));
  EXPECT_GT(kub.c_form, 1e-3);
  EXPECT_GT(kub2.c_form, 1e-3);
  EXPECT_LT(kub.u_form, 2e-6);
  EXPECT_LT(kub2.u_form, 2e-6);
  for (double n : {1.0, 5.0, 80.0, 256.0, 10000.0}) {
    EXPECT_LT(float32_errors(f_kub_coefficients(n, CoeffSource::exact)).u_form, 2e-6) << n;
    EXPECT_LT(float32_errors(f_kub2_coefficients(n, CoeffSource::exact)).u_form, 2e-6) << n;
  }
  RecordProperty("c_form_error_n1000", std::to_string(kub.c_form));
}

// The README's Stability paragraph: F_KUB's c-form in float32 is off by 1.2e-4 at n = 80, 1.9e-3 at 256, 0.031 at
// 1000 and 3.0 at 10000 (each held to 10 % here, the README's two digits); the u-form within 2e-6 for every n in
// [1, 10000] (400 log-spaced n and the table's edges, both cubics).
TEST(Stability, TheReadmeFigures) {
  const std::pair<double, double> figures[] = {{80.0, 1.2e-4}, {256.0, 1.9e-3}, {1000.0, 0.031}, {10000.0, 3.0}};
  for (const auto& [n, typed] : figures) {
    const double measured = float32_errors(f_kub_coefficients(n, CoeffSource::exact)).c_form;
    std::printf("F_KUB c-form float32 error at n = %g: %.3g (README: %g)\n", n, measured, typed);
    EXPECT_NEAR(measured, typed, 0.1 * typed) << n;
  }
  double worst = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double n = i == 400 ? 10000.0 : std::exp(std::log(10000.0) * i / 400);
    worst = std::max({worst, float32_errors(f_kub_coefficients(n, CoeffSource::exact)).u_form,
                      float32_errors(f_kub2_coefficients(n, CoeffSource::exact)).u_form});
  }
  std::printf("u-form float32 error, n in [1, 10000]: %.3g\n", worst);
  EXPECT_LT(worst, 2e-6);
}

}  // namespace
}  // namespace fcomb
