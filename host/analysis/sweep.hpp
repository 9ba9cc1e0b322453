// Error metrics of every (model, source) over a list of shininess values: the data behind `fcomb analyze`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/error_metrics.hpp"
#include "models/model.hpp"

namespace fcomb {

struct SweepRow {
  Model model;
  CoeffSource source;
  double n;
  std::optional<ErrorMetrics> metrics;  // empty when the instance does not exist at n (reason in `unavailable`)
  std::string unavailable;
};

// Every model with every source it supports, at each n (paper fits and F_COMB's paper connect formulas only
// inside their validity range [5, 256]).
// Runs on `threads` worker threads (0: hardware concurrency).
std::vector<SweepRow> sweep_models(const std::vector<double>& ns, unsigned threads = 0);

}  // namespace fcomb
