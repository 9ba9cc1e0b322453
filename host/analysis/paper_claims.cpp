#include "paper_claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace fcomb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> values(const std::vector<SweepRow>& rows, Model m, CoeffSource s, double lo, double hi,
                           double ErrorMetrics::*field) {
  std::vector<double> v;
  for (const SweepRow& r : rows) {
    if (r.model == m && r.source == s && r.n >= lo && r.n <= hi && r.metrics) v.push_back((*r.metrics).*field);
  }
  return v;
}

// The KV share lives in an optional; copy it out so the same helpers apply.
std::vector<SweepRow> with_share(const std::vector<SweepRow>& rows, bool arc) {
  std::vector<SweepRow> out;
  for (SweepRow r : rows) {
    if (r.model != Model::f_comb || !r.metrics) continue;
    const auto& share = arc ? r.metrics->kv_share_arc : r.metrics->kv_share_angle;
    if (!share) continue;
    r.metrics->max_abs = *share;
    out.push_back(r);
  }
  return out;
}

ClaimCheck make(std::string figure, std::string claim, double paper, std::string definition,
                const std::function<double(CoeffSource)>& measure, bool has_fit) {
  ClaimCheck c;
  c.figure = std::move(figure);
  c.claim = std::move(claim);
  c.paper = paper;
  c.measured = measure(CoeffSource::exact);
  c.measured_closed_form = measure(CoeffSource::paper_closed_form);
  c.measured_fit = has_fit ? measure(CoeffSource::paper_fit) : kNaN;
  c.definition = std::move(definition);
  c.reproduced = std::abs(c.measured - paper) <= kClaimTolerance * paper;
  return c;
}

}  // namespace

double max_over_n(const std::vector<SweepRow>& rows, Model m, CoeffSource s, double lo, double hi,
                  double ErrorMetrics::*field) {
  const auto v = values(rows, m, s, lo, hi, field);
  return v.empty() ? kNaN : *std::max_element(v.begin(), v.end());
}

double median_over_n(const std::vector<SweepRow>& rows, Model m, CoeffSource s, double lo, double hi,
                     double ErrorMetrics::*field) {
  auto v = values(rows, m, s, lo, hi, field);
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double mean_over_n(const std::vector<SweepRow>& rows, Model m, CoeffSource s, double lo, double hi,
                   double ErrorMetrics::*field) {
  const auto v = values(rows, m, s, lo, hi, field);
  if (v.empty()) return kNaN;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

std::vector<ClaimCheck> check_paper_claims(const std::vector<SweepRow>& rows) {
  constexpr double lo = 5.0, hi = 256.0;
  std::vector<ClaimCheck> out;
  auto max_abs = [&](Model m) {
    return [&, m](CoeffSource s) { return max_over_n(rows, m, s, lo, hi, &ErrorMetrics::max_abs); };
  };
  const std::string abs_def = "max over integer n in [5, 256] of max over c in [0, 1] of |F - c^n|";
  out.push_back(make("Fig. 7", "max abs error of F_KUB", 0.10, abs_def, max_abs(Model::f_kub), false));
  out.push_back(make("Fig. 7", "max abs error of F_KV", 0.28, abs_def, max_abs(Model::f_kv), false));
  out.push_back(make("Fig. 7", "max abs error of F_COMB", 0.06, abs_def, max_abs(Model::f_comb), true));

  const std::string rel_def =
      "median over integer n in [5, 256] of the max relative error |F - c^n| / c^n in the epicenter "
      "(gamma <= exact connect(n))";
  for (Model m : {Model::f_comb, Model::f_kub, Model::f_kv}) {
    out.push_back(make(
        "Fig. 6", "epicenter max relative error, " + std::string(to_string(m)), 0.0304, rel_def,
        [&, m](CoeffSource s) { return median_over_n(rows, m, s, lo, hi, &ErrorMetrics::max_rel_epicenter); },
        m == Model::f_comb));
  }

  const auto angle_rows = with_share(rows, false), arc_rows = with_share(rows, true);
  auto mean_share = [&](const std::vector<SweepRow>& r) {
    return [&](CoeffSource s) { return mean_over_n(r, Model::f_comb, s, lo, hi, &ErrorMetrics::max_abs); };
  };
  out.push_back(make("Fig. 5", "share of the F_COMB curve computed as F_KV (angle)", 0.402,
                     "mean over integer n in [5, 256] of connect(n) / gamma_tail(n), gamma_tail = where F_KUB2 "
                     "is cut to 0",
                     mean_share(angle_rows), true));
  out.push_back(make("Fig. 5", "share of the F_COMB curve computed as F_KV (arc length)", 0.402,
                     "mean over integer n in [5, 256] of the arc length of (gamma [rad], F_COMB) on [0, connect] "
                     "over that on [0, gamma_tail]",
                     mean_share(arc_rows), true));
  return out;
}

}  // namespace fcomb
