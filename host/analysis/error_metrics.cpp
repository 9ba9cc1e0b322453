#include "error_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "models/blinn_phong.hpp"
#include "models/connect.hpp"
#include "models/domain.hpp"
#include "models/f_kub2.hpp"
#include "models/lobe_variable.hpp"

namespace fcomb {
namespace {

void add_both_sides(std::vector<double>& grid, double u, double n) {
  if (!(u > 0.0 && u < n)) return;
  const double c = 1.0 - u / n;
  grid.push_back(c);
  grid.push_back(std::nextafter(c, 0.0));
  grid.push_back(std::nextafter(c, 1.0));
}

double arc_length(const ModelInstance& m, double gamma0, double gamma1, int steps) {
  double length = 0.0, g_prev = gamma0, f_prev = m(std::cos(gamma0));
  for (int i = 1; i <= steps; ++i) {
    const double g = gamma0 + (gamma1 - gamma0) * i / steps, f = m(std::cos(g));
    length += std::hypot(g - g_prev, f - f_prev);
    g_prev = g;
    f_prev = f;
  }
  return length;
}

}  // namespace

double epicenter_u(double n) {
  try {
    if (const auto u = connect_u_exact(f_kub2_coefficients(n, CoeffSource::exact))) return *u;
  } catch (const DomainError&) {
  }
  return u_at_level(kFkub2JunctionLevel, n);
}

std::vector<double> error_grid(const ModelInstance& m) {
  const double n = m.n();
  constexpr int kU = 32768, kAngle = 4096;
  std::vector<double> grid;
  grid.reserve(kU + kAngle + 8);
  const double u_max = std::min(n, 40.0);
  for (int i = 0; i <= kU; ++i) grid.push_back(1.0 - (u_max * i / kU) / n);
  for (int i = 0; i <= kAngle; ++i) grid.push_back(std::cos(0.5 * std::numbers::pi * i / kAngle));
  // Both sides of every switch of a host-coefficient lobe, where its largest errors (the jumps) are.
  if (const LobeShape* s = m.shape()) {
    if (s->has_head()) add_both_sides(grid, s->u_junction, n);
    add_both_sides(grid, s->u_tail, n);
  }
  return grid;
}

ErrorMetrics measure_error(const ModelInstance& m, double epi_u) {
  const double n = m.n();
  ErrorMetrics e;
  for (double c : error_grid(m)) {
    const double exact = blinn_phong(c, n), err = std::abs(m(c) - exact);
    if (err > e.max_abs) {
      e.max_abs = err;
      e.c_at_max_abs = c;
    }
    if (lobe_u(c, n) <= epi_u && exact > 0.0) e.max_rel_epicenter = std::max(e.max_rel_epicenter, err / exact);
  }
  constexpr int kRms = 8192;
  const double u_rms = std::min(n, 10.0);
  double sum = 0.0;
  for (int i = 0; i < kRms; ++i) {
    const double c = 1.0 - (u_rms * (i + 0.5) / kRms) / n, d = m(c) - blinn_phong(c, n);
    sum += d * d;
  }
  e.rms = std::sqrt(sum / kRms);
  if (const auto* p = m.comb()) {
    // Stop just short of the tail: whether the last sample lands on the cut (adding the jump to 0 to the arc)
    // would otherwise depend on rounding.
    const double g_connect = angle_from_u(p->u_connect, n), g_tail = angle_from_u(p->kub2.u_tail, n) * (1.0 - 1e-9);
    e.kv_share_angle = g_connect / g_tail;
    constexpr int kArc = 8192;
    const double head = arc_length(m, 0.0, g_connect, kArc), tail = arc_length(m, g_connect, g_tail, kArc);
    e.kv_share_arc = head / (head + tail);
  }
  return e;
}

}  // namespace fcomb
