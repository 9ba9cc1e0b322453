#include "connect.hpp"

#include <algorithm>
#include <cmath>

#include "domain.hpp"
#include "f_kub2.hpp"
#include "f_kv.hpp"
#include "lobe_variable.hpp"

namespace fcomb {
namespace {

// F_KV - F_KUB2 in u, both unclipped.
double junction_gap(const CubicCoefficients& k, double u) {
  return (1.0 - u / k.n) * (1.0 - kFkvSlope * u) - cubic_u_form(k, u);
}

}  // namespace

std::optional<double> connect_u_exact(const CubicCoefficients& kub2) {
  // Both curves vanish at c = 0 (u = n); that shared root is not a junction, so stop short of it.
  const double u_end = std::min({kub2.u_tail, 1.0 / kFkvSlope, kub2.n * (1.0 - 1e-9)});
  const double u_e = -kub2.n * std::expm1(-kFkub2JunctionExponent / kub2.n);
  // The gap is a cubic in u: bracket every sign change on a fine scan, bisect each to the last bit, and keep the
  // root nearest the 0.6 level, where the paper places the junction.
  constexpr int kScan = 4096;
  std::optional<double> best;
  double u0 = 0.0, g0 = junction_gap(kub2, u0);
  for (int i = 1; i <= kScan; ++i) {
    const double u1 = u_end * i / kScan, g1 = junction_gap(kub2, u1);
    if ((g0 < 0.0) != (g1 < 0.0) || g1 == 0.0) {
      double lo = u0, hi = u1, glo = g0;
      for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        const double gm = junction_gap(kub2, mid);
        if ((gm < 0.0) == (glo < 0.0)) {
          lo = mid;
          glo = gm;
        } else {
          hi = mid;
        }
      }
      const double root = 0.5 * (lo + hi);
      if (!best || std::abs(root - u_e) < std::abs(*best - u_e)) best = root;
    }
    u0 = u1;
    g0 = g1;
  }
  return best;
}

double connect_angle_paper_precise(double n) {
  require_shininess(n, kPaperFitMinN, kPaperFitMaxN, "connect (paper_precise)");
  const double n2 = n * n, n3 = n2 * n, n4 = n3 * n;
  double x;
  if (n >= 32.0) {
    const double disc = 15625 * n4 + 8453383423744 * n2 - 564728000 * n3 + 31208448000000 - 16664864256000 * n;
    x = (1304125 * n2 - 5360000 + 5522912 * n - std::sqrt(disc)) / (2 * (652125 * n2 + 1632000 * n + 92000));
  } else {
    const double n5 = n4 * n, n6 = n5 * n;
    const double num = -110336e3 + 1875 * n3 + 20744e3 * n2 + 90990592 * n;
    const double disc = 12808617984e6 + 86744733184e3 * n3 + 1636015759294464 * n2 - 918864330752e4 * n + 3515625 * n6 +
                        7779e7 * n5 - 473520128e4 * n4;
    const double den = 2 * (26112000 * n + 10434000 * n2 + 1472000);
    x = num / den - std::sqrt(disc) / den;  // printed as "·": read as "−"
  }
  if (!(x >= -1.0 && x <= 1.0)) throw DomainError("connect (paper_precise): formula leaves [-1, 1]");
  return std::acos(x);
}

double connect_angle_paper_simplified(double n) {
  require_shininess(n, kPaperFitMinN, kPaperFitMaxN, "connect (paper_simplified)");
  auto p = [](int k) { return std::ldexp(1.0, -k); };
  const double n2 = n * n;
  if (n < 32.0) return (p(12) + p(18)) * n2 - p(6) * n + (p(1) - p(4) - p(6) - p(7) - p(9));
  if (n < 100.0) return (p(16) - p(20) - p(21)) * n2 - (p(7) - p(8) - p(10) + p(15)) * n + (p(2) + p(7) + p(10));
  return p(20) * n2 - (p(11) + p(14) + p(15)) * n + (p(3) + p(6) + p(7));
}

double connect_u_from_angle(double angle, double n) {
  const double s = std::sin(0.5 * angle);
  return 2.0 * n * s * s;
}

}  // namespace fcomb
