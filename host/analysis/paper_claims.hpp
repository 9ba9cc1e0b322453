// The paper's quantitative claims (Figs. 5-7) set beside what fcomb measures, with the definition used for each.
#pragma once

#include <string>
#include <vector>

#include "analysis/sweep.hpp"

namespace fcomb {

struct ClaimCheck {
  std::string figure;     // "Fig. 7"
  std::string claim;      // "max abs error of F_KUB"
  double paper = 0.0;     // the printed value (fractions, not percent)
  double measured = 0.0;  // ours, exact coefficients
  double measured_closed_form = 0.0;
  double measured_fit = 0.0;  // NaN where the model has no fit
  std::string definition;     // how `measured` was computed
  bool reproduced = false;    // |measured - paper| <= 10 % of paper (the paper's values are read off plots)
};

// Relative tolerance for "reproduced": the paper prints one or two significant digits read off its plots.
inline constexpr double kClaimTolerance = 0.10;

// Summaries over n in [5, 256] of `rows` (which must cover those integers for every model and source).
std::vector<ClaimCheck> check_paper_claims(const std::vector<SweepRow>& rows);

// Statistic helpers over the rows of one (model, source) with n in [lo, hi]; NaN when there are none.
double max_over_n(const std::vector<SweepRow>& rows, Model m, CoeffSource s, double lo, double hi,
                  double ErrorMetrics::*field);
double median_over_n(const std::vector<SweepRow>& rows, Model m, CoeffSource s, double lo, double hi,
                     double ErrorMetrics::*field);
double mean_over_n(const std::vector<SweepRow>& rows, Model m, CoeffSource s, double lo, double hi,
                   double ErrorMetrics::*field);

}  // namespace fcomb
