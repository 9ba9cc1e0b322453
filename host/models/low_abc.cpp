#include "low_abc.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "domain.hpp"
#include "lobe_variable.hpp"

namespace fcomb {
namespace {

void require_abc(double b, double c) {
  if (!(b > 0.0) || !std::isfinite(b) || !(c > 0.0) || !std::isfinite(c)) {
    throw DomainError(fmt::format("ABC distribution needs B > 0 and C > 0 (finite), not B = {}, C = {}", b, c));
  }
}

// 20-point Gauss-Legendre nodes and weights on [-1, 1], by Newton's iteration on P_20 (done once).
struct GaussLegendre {
  static constexpr int kN = 20;
  std::array<double, kN> x{}, w{};
  GaussLegendre() {
    for (int i = 0; i < kN; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (kN + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= kN; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = kN * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

// Integral over [0, 1] of a function peaked at 0 with width ~`width`: geometric panels from width/64 up, so the
// peak and the long tail are both resolved (relative error < 1e-12 for the integrands here).
template <class F>
double integrate_peaked(F f, double width) {
  static const GaussLegendre gl;
  double sum = 0.0;
  double a = 0.0;
  double b = std::min(1.0, width / 64.0);
  while (a < 1.0) {
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int i = 0; i < GaussLegendre::kN; ++i) sum += gl.w[i] * half * f(mid + half * gl.x[i]);
    a = b;
    b = std::min(1.0, std::max(2.0 * b, b + width / 64.0));
  }
  return sum;
}

// ((1 + B)^k - 1) / k, with its limit log1p(B) at k = 0.
double g(double k, double log1p_b) { return k == 0.0 ? log1p_b : std::expm1(k * log1p_b) / k; }

double x_of(double n_dot_h, AbcArgument arg) {
  const double c = clamp_cosine(n_dot_h);
  return arg == AbcArgument::squared ? 1.0 - c : std::sqrt(1.0 - c);
}

}  // namespace

double s_abc(double n_dot_h, const AbcParams& p) {
  require_abc(p.b, p.c);
  if (!(p.a > 0.0) || !std::isfinite(p.a)) throw DomainError(fmt::format("ABC amplitude A must be > 0, not {}", p.a));
  // (1 + B x)^-C as exp(-C log1p(B x)): exact near the peak where B x is small.
  return p.a * std::exp(-p.c * std::log1p(p.b * x_of(n_dot_h, p.argument)));
}

double abc_normalization(double b, double c, AbcArgument argument) {
  require_abc(b, c);
  double integral = 0.0;  // integral_0^1 S(c)/A c dc
  if (argument == AbcArgument::squared && b >= 0.05) {
    // With x = 1 - c and w = 1 + B x: integral_0^1 (1 - x) w^-C dx = G(1-C)/B - (G(2-C) - G(1-C))/B^2, where
    // G(k) = integral_1^(1+B) w^(k-1) dw = ((1+B)^k - 1)/k.
    const double l = std::log1p(b);
    const double g1 = g(1.0 - c, l), g2 = g(2.0 - c, l);
    integral = g1 / b - (g2 - g1) / (b * b);
  } else if (argument == AbcArgument::squared) {
    integral = integrate_peaked([&](double x) { return (1.0 - x) * std::exp(-c * std::log1p(b * x)); }, 1.0 / b);
  } else {
    // c = 1 - y^2, dc = 2 y dy: integral_0^1 (1 - y^2) (1 + B y)^-C 2 y dy, smooth in y.
    integral =
        integrate_peaked([&](double y) { return (1.0 - y * y) * std::exp(-c * std::log1p(b * y)) * 2.0 * y; }, 1.0 / b);
  }
  return 1.0 / (2.0 * std::numbers::pi * integral);
}

double low_abc(const BrdfCosines& k, const AbcParams& p) {
  const double s = s_abc(k.n_dot_h, p);         // validates a, b, c
  const double f = f_schlick(k.v_dot_h, p.f0);  // validates f0
  if (!(k.n_dot_l > 0.0)) return 0.0;
  const auto denom = [](double c) { return std::clamp(std::isnan(c) ? 0.0 : c, kMinBrdfCosine, 1.0); };
  const double nl = denom(k.n_dot_l), nv = denom(k.n_dot_v);
  return s * f * g_cook_torrance(k.n_dot_h, nv, nl, k.v_dot_h) / (nl * nv);
}

double low_abc(const Vec3& n, const Vec3& l, const Vec3& v, const AbcParams& p) {
  return low_abc(brdf_cosines(n, l, v), p);
}

}  // namespace fcomb
