#include "f_pieces.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "domain.hpp"
#include "lobe_variable.hpp"
#include "remez.hpp"

namespace fcomb {
namespace {

double lobe_at_u(double u, double n) { return u >= n ? 0.0 : std::pow(1.0 - u / n, n); }

double piece_value(const CubicPieces& p, double u) {
  const double s = u * p.k / p.u_tail;
  const int i = std::clamp(static_cast<int>(std::min(s, 1e9)), 0, p.k - 1);
  return cubic_piece(p, i, s - i);
}

double measured_error(const CubicPieces& p) {
  double worst = 0.0;
  const double u_max = std::min(p.n, p.u_tail * 1.5 + 1.0);
  constexpr int kSteps = 20000;
  for (int i = 0; i <= kSteps; ++i) {
    const double u = u_max * i / kSteps;
    const double f = u < p.u_tail ? std::clamp(piece_value(p, u), 0.0, 1.0) : 0.0;
    worst = std::max(worst, std::abs(f - lobe_at_u(u, p.n)));
  }
  return std::max(worst, lobe_at_u(p.u_tail, p.n));  // the step at the tail itself
}

CubicPieces fit_with(int k, double n, double u_tail) {
  CubicPieces p;
  p.n = n;
  p.k = k;
  p.u_tail = u_tail;
  const double h = u_tail / k;
  for (int i = 0; i < k; ++i) {
    const double a = i * h;
    const auto r = remez([&](double t) { return lobe_at_u(a + t * h, n); }, 3, 0.0, 1.0);
    for (int j = 0; j < 4; ++j)
      p.t_coeff[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = r.coefficients[static_cast<std::size_t>(j)];
  }
  p.max_error = measured_error(p);
  return p;
}

}  // namespace

double cubic_piece(const CubicPieces& p, int i, double t) {
  const auto& b = p.t_coeff[static_cast<std::size_t>(i)];
  return b[0] + t * (b[1] + t * (b[2] + t * b[3]));
}

double max_piece_jump(const CubicPieces& p) {
  double worst = 0.0;
  for (int i = 0; i + 1 < p.k; ++i)
    worst = std::max(worst, std::abs(cubic_piece(p, i, 1.0) - cubic_piece(p, i + 1, 0.0)));
  return worst;
}

CubicPieces fit_cubic_pieces(double n, double target) {
  require_shininess(n, kMinShininess, kMaxShininess, "F_PIECES");
  if (!(target >= 1e-5 && target <= 0.1))
    throw DomainError(fmt::format("F_PIECES: target {} outside [1e-5, 0.1]", target));
  // u where c^n = target / 2, or the end of the lobe (c = 0) for small n.
  const double u_tail = std::min(n, u_at_level(0.5 * target, n));
  CubicPieces best;
  for (int k = 1; k <= kMaxPieces; ++k) {
    best = fit_with(k, n, u_tail);
    if (best.max_error <= target) break;
  }
  return best;
}

double cubic_pieces(double c, const CubicPieces& p) {
  c = clamp_cosine(c);
  const double u = lobe_u(c, p.n);
  if (!(u < p.u_tail)) return 0.0;
  return std::clamp(piece_value(p, u), 0.0, 1.0);
}

}  // namespace fcomb
