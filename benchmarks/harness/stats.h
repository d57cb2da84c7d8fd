#pragma once
// Summary statistics of a sample.
#include <vector>

namespace handover {

struct Stats {
  double mean = 0, median = 0, p95 = 0, max = 0;
  int count = 0;
};

// Percentiles by linear interpolation between order statistics; all zero for an empty sample.
Stats summarize(std::vector<double> values);

}  // namespace handover
