#include "f_comb_minimax_pp.hpp"

#include <cmath>

#include "domain.hpp"

namespace fcomb {

MinimaxFcomb minimax_fcomb_per_pixel(double n) {
  require_shininess(n, kMinimaxPpMinN, kMinimaxPpMaxN, "per-pixel minimax F_COMB");
  const MinimaxPpLobe<double> l = minimax_pp_lobe(n);
  MinimaxFcomb m;
  m.n = n;
  m.q = {1.0, l.head[0], l.head[1]};
  m.b = l.b;
  m.u_junction = l.head[2];
  m.u_tail = n;
  const double uj = m.u_junction;
  m.junction_jump =
      std::abs(1.0 + uj * (m.q[1] + uj * m.q[2]) - (m.b[0] + uj * (m.b[1] + uj * (m.b[2] + uj * m.b[3]))));
  m.tail_jump = 0.0;  // the cut at u = n is where c^n is 0, and max(p, 0) is 0 there
  m.max_error = minimax_fcomb_measured_error(m);
  return m;
}

}  // namespace fcomb
