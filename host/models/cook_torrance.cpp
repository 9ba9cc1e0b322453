#include "cook_torrance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "domain.hpp"
#include "lobe_variable.hpp"

namespace fcomb {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Vec3 normalized(const Vec3& a) {
  const double len = std::sqrt(dot(a, a));
  if (!(len > 0.0) || !std::isfinite(len)) return {};
  return {a.x / len, a.y / len, a.z / len};
}

void require_alpha2(double alpha2) {
  if (!(alpha2 > 0.0) || !std::isfinite(alpha2)) {
    throw DomainError(fmt::format("Beckmann alpha^2 must be positive and finite, not {}", alpha2));
  }
}

void require_f0(double f0) {
  if (!(f0 >= 0.0 && f0 <= 1.0)) throw DomainError(fmt::format("Fresnel F0 must be in [0, 1], not {}", f0));
}

// The clamps shared by both forms: 0 for light below the horizon, else the denominators' cosines.
bool lit(const BrdfCosines& k) { return k.n_dot_l > 0.0; }  // false for NaN too
double denominator_cosine(double c) { return std::clamp(std::isnan(c) ? 0.0 : c, kMinBrdfCosine, 1.0); }

}  // namespace

BrdfCosines brdf_cosines(const Vec3& n, const Vec3& l, const Vec3& v) {
  const Vec3 N = normalized(n), L = normalized(l), V = normalized(v);
  const Vec3 H = normalized({L.x + V.x, L.y + V.y, L.z + V.z});
  return {dot(N, L), dot(N, V), dot(N, H), dot(V, H)};
}

double d_beckmann(double n_dot_h, double alpha2) {
  require_alpha2(alpha2);
  const double c = clamp_cosine(n_dot_h);
  if (c == 0.0) return 0.0;
  const double c2 = c * c;
  // -tan^2 / alpha^2 with tan^2 = (1 - c)(1 + c) / c^2. Below exp's underflow (c^2 = 0 gives -inf) D is 0, which
  // also keeps c^4 in the division away from 0.
  const double e = -(1.0 - c) * (1.0 + c) / (c2 * alpha2);
  if (!(e > -745.0)) return 0.0;
  return std::exp(e) / (std::numbers::pi * alpha2 * c2 * c2);
}

double f_schlick(double v_dot_h, double f0) {
  require_f0(f0);
  const double c = clamp_cosine(v_dot_h);
  const double m = 1.0 - c;
  const double m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
}

double g_cook_torrance(double n_dot_h, double n_dot_v, double n_dot_l, double v_dot_h) {
  const double nh = clamp_cosine(n_dot_h), nv = clamp_cosine(n_dot_v), nl = clamp_cosine(n_dot_l);
  const double vh = denominator_cosine(v_dot_h);
  const double k = 2.0 * nh / vh;
  return std::min({1.0, k * nv, k * nl});
}

double cook_torrance(const BrdfCosines& k, const CookTorranceParams& p) {
  require_alpha2(p.alpha2);
  require_f0(p.f0);
  if (!lit(k)) return 0.0;
  const double nl = denominator_cosine(k.n_dot_l), nv = denominator_cosine(k.n_dot_v);
  const double d = d_beckmann(k.n_dot_h, p.alpha2);
  const double f = f_schlick(k.v_dot_h, p.f0);
  const double g = g_cook_torrance(k.n_dot_h, nv, nl, k.v_dot_h);
  return d * f * g / (4.0 * nl * nv);
}

double cook_torrance(const Vec3& n, const Vec3& l, const Vec3& v, const CookTorranceParams& p) {
  return cook_torrance(brdf_cosines(n, l, v), p);
}

double cook_torrance_paper_printed(const BrdfCosines& k, const CookTorranceParams& p) {
  require_alpha2(p.alpha2);
  require_f0(p.f0);
  if (!lit(k)) return 0.0;
  const double nl = denominator_cosine(k.n_dot_l), nv = denominator_cosine(k.n_dot_v);
  return d_beckmann(k.n_dot_h, p.alpha2) * f_schlick(k.v_dot_h, p.f0) * g_cook_torrance(k.n_dot_h, nv, nl, k.v_dot_h) /
         (4.0 * std::numbers::pi * nl);
}

}  // namespace fcomb
