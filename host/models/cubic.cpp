#include "cubic.hpp"

#include <algorithm>
#include <cmath>

#include "domain.hpp"
#include "lobe_variable.hpp"

namespace fcomb {
namespace {

// First u in (0, n) where p'(u) = b1 + 2 b2 u + 3 b3 u^2 changes sign from negative, else n.
double first_minimum_u(const std::array<double, 4>& b, double n) {
  const double qa = 3.0 * b[3], qb = 2.0 * b[2], qc = b[1];
  double roots[2];
  int count = 0;
  if (qa == 0.0) {
    if (qb != 0.0) roots[count++] = -qc / qb;
  } else {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      // Citardauq form for the root that the textbook formula would cancel.
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      roots[count++] = q / qa;
      if (q != 0.0) roots[count++] = qc / q;
    }
  }
  double best = n;
  for (int i = 0; i < count; ++i) {
    const double u = roots[i];
    // A local minimum of p: p'' = qb + 2 qa u > 0 there.
    if (u > 0.0 && u < best && qb + 2.0 * qa * u > 0.0) best = u;
  }
  return best;
}

// The tail: the first minimum if the cubic is still positive there; otherwise its first zero (2 < n < 3, where
// the dip crosses 0, and n < 2, where the only zero is the (0, 0) node at u = n).

double tail_u(const std::array<double, 4>& b, double n) {
  auto p = [&](double u) { return b[0] + u * (b[1] + u * (b[2] + u * b[3])); };
  const double u_min = first_minimum_u(b, n);
  if (u_min < n && p(u_min) > 0.0) return u_min;
  // p is decreasing on (0, u_min) and p(u_min) <= 0 (or u_min = n, where p = 0): bisect for the first zero.
  double lo = 0.0, hi = u_min;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (p(mid) > 0.0 ? lo : hi) = mid;
  }
  return lo;
}

void fill_paper_from_u(CubicCoefficients& k) {
  const double n = k.n;
  const double b1 = k.b[1] * n, b2 = k.b[2] * n * n, b3 = k.b[3] * n * n * n;
  // p = b0 + b1 t + b2 t^2 + b3 t^3 with t = 1 - c.
  k.A = -b3;
  k.B = b2 + 3.0 * b3;
  k.C = -b1 - 2.0 * b2 - 3.0 * b3;
}

}  // namespace

CubicCoefficients CubicCoefficients::from_paper_form(double n, double A, double B, double C) {
  require_shininess(n, kMinShininess, kMaxShininess, "cubic coefficients");
  if (!std::isfinite(A) || !std::isfinite(B) || !std::isfinite(C)) {
    throw DomainError("cubic coefficients: non-finite coefficient");
  }
  CubicCoefficients k;
  k.n = n;
  k.A = A;
  k.B = B;
  k.C = C;
  // p(1 - t) = (A + B + C) - (3A + 2B + C) t + (3A + B) t^2 - A t^3, then t = u / n.
  k.b = {A + B + C, -(3.0 * A + 2.0 * B + C) / n, (3.0 * A + B) / (n * n), -A / (n * n * n)};
  k.u_tail = tail_u(k.b, n);
  return k;
}

CubicCoefficients CubicCoefficients::through_nodes(double n, const std::array<double, 4>& u,
                                                   const std::array<double, 4>& value) {
  require_shininess(n, kMinShininess, kMaxShininess, "cubic coefficients");
  std::array<double, 4> d = value;  // divided differences, in place
  for (int level = 1; level < 4; ++level) {
    for (int i = 3; i >= level; --i) d[i] = (d[i] - d[i - 1]) / (u[i] - u[i - level]);
  }
  // Newton form -> monomials in u: poly = d3; poly = poly (u - u_i) + d_i for i = 2, 1, 0.
  std::array<double, 4> m{d[3], 0.0, 0.0, 0.0};  // m[j] = coefficient of u^j
  int degree = 0;
  for (int i = 2; i >= 0; --i) {
    std::array<double, 4> next{};
    for (int j = 0; j <= degree; ++j) {
      next[j + 1] += m[j];
      next[j] -= m[j] * u[i];
    }
    next[0] += d[i];
    m = next;
    ++degree;
  }
  CubicCoefficients k;
  k.n = n;
  k.b = m;
  fill_paper_from_u(k);
  k.u_tail = tail_u(k.b, n);
  return k;
}

double cubic_paper_form(const CubicCoefficients& k, double c) { return ((k.A * c + k.B) * c + k.C) * c; }

double cubic_u_form(const CubicCoefficients& k, double u) { return k.b[0] + u * (k.b[1] + u * (k.b[2] + u * k.b[3])); }

double cubic_lobe(const CubicCoefficients& k, double c) {
  c = clamp_cosine(c);
  const double u = lobe_u(c, k.n);
  if (!(u < k.u_tail)) return 0.0;
  return std::clamp(cubic_u_form(k, u), 0.0, 1.0);
}

}  // namespace fcomb
