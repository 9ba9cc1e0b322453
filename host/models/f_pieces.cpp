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
  // u where c^n = level, or the end of the lobe (c = 0) for small n.
  const auto tail_at = [n](double level) { return std::min(n, u_at_level(level, n)); };
  // Reachable: the tail where c^n = target / 2, so the cut costs at most half the budget.
  const double u_tail = tail_at(0.5 * target);
  for (int k = 1; k < kMaxPieces; ++k) {
    CubicPieces p = fit_with(k, n, u_tail);
    if (p.max_error <= target) return p;
  }
  CubicPieces best = fit_with(kMaxPieces, n, u_tail);
  if (best.max_error <= target) return best;
  // Out of reach with the half-target tail: the pieces' error, not the cut, is what exceeds the target, so a
  // tail further in (shorter pieces, a larger step at the cut) does better. Keeping the half-target tail here
  // made an unreachable target return a worse fit than a reachable, larger one (2e-4 gave 2.55e-4 at n = 80,
  // where 3e-4 gives 2.2e-4). The max error against the cut's level is unimodal (the cut's step grows, the pieces'
  // error shrinks), so a coarse log grid brackets its minimum and a golden-section search refines it.
  const auto fit_at = [&](double log_level) { return fit_with(kMaxPieces, n, tail_at(std::exp(log_level))); };
  const double lo = std::log(0.5 * target);
  const double hi = std::log(std::min(0.5, 64.0 * target));
  constexpr int kGrid = 12;
  int best_i = 0;
  for (int i = 0; i <= kGrid; ++i) {
    CubicPieces p = i == 0 ? best : fit_at(lo + (hi - lo) * i / kGrid);
    if (p.max_error < best.max_error) {
      best = p;
      best_i = i;
    }
  }
  double a = lo + (hi - lo) * std::max(best_i - 1, 0) / kGrid;
  double b = lo + (hi - lo) * std::min(best_i + 1, kGrid) / kGrid;
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  CubicPieces p1 = fit_at(x1), p2 = fit_at(x2);
  for (int it = 0; it < 12; ++it) {
    if (p1.max_error < p2.max_error) {
      b = x2;
      x2 = x1;
      p2 = p1;
      x1 = b - phi * (b - a);
      p1 = fit_at(x1);
    } else {
      a = x1;
      x1 = x2;
      p1 = p2;
      x2 = a + phi * (b - a);
      p2 = fit_at(x2);
    }
  }
  for (const CubicPieces* p : {&p1, &p2})
    if (p->max_error < best.max_error) best = *p;
  return best;
}

double cubic_pieces(double c, const CubicPieces& p) {
  c = clamp_cosine(c);
  const double u = lobe_u(c, p.n);
  if (!(u < p.u_tail)) return 0.0;
  return std::clamp(piece_value(p, u), 0.0, 1.0);
}

}  // namespace fcomb
