// Summary statistics for benchmark samples: medians and spread, never a lone mean.
#pragma once

#include <vector>

namespace fcomb::bench {

struct Stats {
  double median = 0.0;
  double p25 = 0.0, p75 = 0.0;  // interquartile range
  double min = 0.0, max = 0.0;
  std::size_t count = 0;
};

// Linear-interpolated quantiles; an empty sample gives all zeros.
Stats summarize(std::vector<double> samples);

}  // namespace fcomb::bench
