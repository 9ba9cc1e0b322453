// How far the paper's printed coefficient formulas and fits are from the exact solve.
#pragma once

#include <string>
#include <vector>

namespace fcomb {

struct SourceDistanceRow {
  std::string item;  // e.g. "f_kub2 paper_fit", "connect paper_precise"
  double n;
  double coeff_rel = 0.0;  // max over A, B, C of |source - exact| / max(|A|, |B|, |C|) of exact (cubics)
  // max of |model(source) - model(exact)| over u in [0, min of both tails]: the lobes where both are defined.
  // The tail points move with the coefficients; that shift is reported apart (a shifted cut moves a jump of
  // p(u_tail), which would otherwise swamp the comparison).
  double function_abs = 0.0;
  double tail_shift_u = 0.0;  // |u_tail(source) - u_tail(exact)|
  double connect_deg = 0.0;   // |connect(source) - connect(exact)| in degrees (connect items)
};

// Cubic items for every n in `ns` within their domain; connect items for n in [5, 256].
std::vector<SourceDistanceRow> source_distances(const std::vector<double>& ns);

}  // namespace fcomb
