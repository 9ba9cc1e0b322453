// Why the shaders use the u-form: the paper's c-form in float32 cancels catastrophically near c = 1.
// Float32 arithmetic on the CPU (this file is built with -ffp-contract=off, so no fused steps) stands in for a
// GPU's; `fcomb conform` measures the real thing on the device.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

}  // namespace
}  // namespace fcomb
