#include "roughness_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "domain.hpp"
#include "lobe_variable.hpp"

namespace fcomb {
namespace {

// The comparison grid: c uniform on [0, 1] plus points crowded into the lobe (1 - c up to 30/n).
std::vector<double> lobe_grid(double n) {
  std::vector<double> cs;
  constexpr int kN = 20000;
  for (int i = 0; i <= kN; ++i) cs.push_back(static_cast<double>(i) / kN);
  const double span = std::min(1.0, 30.0 / n);
  for (int i = 1; i <= kN; ++i) cs.push_back(1.0 - span * i / kN);
  return cs;
}

// 1 - c where the decreasing shape s(c) crosses `level` (bisection on 1 - c in [0, 1]).
template <class Shape>
double x_at_level(Shape shape, double level) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shape(1.0 - mid) > level ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

template <class Shape>
LobeMatch match(Shape shape, double n) {
  LobeMatch m;
  for (double c : lobe_grid(n)) m.max_abs = std::max(m.max_abs, std::abs(shape(c) - std::pow(c, n)));
  const auto rel_at = [&](double level) {
    const double c = 1.0 - u_at_level(level, n) / n;
    return (shape(c) - level) / level;
  };
  m.rel_at_half = rel_at(0.5);
  m.rel_at_tenth = rel_at(0.1);
  m.half_width_ratio = x_at_level(shape, 0.5) / (u_at_level(0.5, n) / n);
  return m;
}

}  // namespace

double beckmann_alpha2_from_shininess(double n) {
  require_shininess(n, kMinShininess, kMaxShininess, "Beckmann roughness from shininess");
  return 2.0 / (n + 2.0);
}

double shininess_from_beckmann_alpha2(double alpha2) {
  if (!(alpha2 > 0.0 && alpha2 <= 2.0)) {
    throw DomainError(fmt::format("Beckmann alpha^2 must be in (0, 2] for a shininess n >= 0, not {}", alpha2));
  }
  return 2.0 / alpha2 - 2.0;
}

CookTorranceParams cook_torrance_from_shininess(double n, double f0) {
  CookTorranceParams p;
  p.alpha2 = beckmann_alpha2_from_shininess(n);
  p.f0 = f0;
  f_schlick(1.0, f0);  // validates f0 here rather than at the first evaluation
  return p;
}

AbcParams low_abc_from_shininess(double n, double c, double f0, AbcArgument argument) {
  require_shininess(n, kMinShininess, kMaxShininess, "ABC roughness from shininess");
  if (!(c > 0.0) || !std::isfinite(c)) throw DomainError(fmt::format("ABC exponent C must be > 0, not {}", c));
  const double x_half = u_at_level(0.5, n) / n;       // 1 - 2^(-1/n), via expm1
  const double lift = std::expm1(std::log(2.0) / c);  // 2^(1/C) - 1
  AbcParams p;
  p.c = c;
  p.b = lift / (argument == AbcArgument::squared ? x_half : std::sqrt(x_half));
  p.a = abc_normalization(p.b, p.c, argument);
  p.f0 = f0;
  p.argument = argument;
  f_schlick(1.0, f0);
  return p;
}

LobeMatch beckmann_lobe_match(double n) {
  const double alpha2 = beckmann_alpha2_from_shininess(n);
  const double peak = d_beckmann(1.0, alpha2);
  return match([&](double c) { return d_beckmann(c, alpha2) / peak; }, n);
}

LobeMatch abc_lobe_match(double n, double c, AbcArgument argument) {
  const AbcParams p = low_abc_from_shininess(n, c, kDefaultF0, argument);
  return match([&](double cos) { return s_abc(cos, p) / p.a; }, n);
}

}  // namespace fcomb
