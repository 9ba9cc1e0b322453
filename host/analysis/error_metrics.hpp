// Error of one model instance against exact Blinn-Phong c^n on a dense c grid, with the definitions used for the
// paper's figures (docs: README "Reproducing the paper").
#pragma once

#include <optional>
#include <vector>

#include "models/model.hpp"

namespace fcomb {

struct ErrorMetrics {
  double max_abs = 0.0;            // max |F - c^n| over c in [0, 1]
  double c_at_max_abs = 0.0;       // where it occurs
  double max_rel_epicenter = 0.0;  // max |F - c^n| / c^n over the epicenter zone (fraction)
  double rms = 0.0;                // RMS of F - c^n over u = n (1 - c) in [0, min(n, 10)], uniform in c
  // F_COMB only: share of the highlight computed as F_KV. Angle: connect / gamma_tail. Arc: arc length of the
  // curve (gamma [rad], F) over [0, connect] divided by that over [0, gamma_tail]; gamma_tail = end of F_KUB2.
  std::optional<double> kv_share_angle;
  std::optional<double> kv_share_arc;
};

// The epicenter zone, u <= epicenter_u(n): F_COMB's F_KV part for exact coefficients (u of the exact connect
// root), or where c^n >= 0.6 when that root does not exist. The same zone is used for every model at one n.
double epicenter_u(double n);

// Sample points in c: 32768 uniform in u over [0, min(n, 40)], 4096 uniform in angle over [0, pi/2], and both
// sides of the instance's own discontinuities (junction and tail), so jumps are never stepped over.
std::vector<double> error_grid(const ModelInstance& m);

ErrorMetrics measure_error(const ModelInstance& m, double epicenter_u);

}  // namespace fcomb
