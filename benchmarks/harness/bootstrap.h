#pragma once
// 95% confidence intervals for a suite's figures by a percentile bootstrap over configurations: a
// configuration's episodes share a scenario and are run until a number of successes, so they are not
// independent draws; configurations are independent (one scenario each). Each resample draws as many configurations
// as there are, with replacement, and pools their episodes. Seeded: the same results give the same
// intervals.
#include <cmath>
#include <cstdint>
#include <vector>

namespace handover {

// One configuration's episodes of one method.
struct ConfigurationSample {
  int episodes = 0, successes = 0;
  std::vector<double> approach_s, total_s;  // of the successful episodes that have them
};

struct Interval {
  double low = NAN, high = NAN;  // NaN where no resample had a value
};

struct SuiteIntervals {
  Interval success_rate;  // successes / episodes over the pooled configurations
  Interval approach_mean_s, total_mean_s;  // means over the pooled successful episodes
};

// The point estimates: successes / episodes and the mean times, all configurations pooled.
struct SuiteFigures {
  double success_rate = NAN, approach_mean_s = NAN, total_mean_s = NAN;
};
SuiteFigures pooledFigures(const std::vector<ConfigurationSample>& configurations);

// Intervals of one method's figures.
SuiteIntervals bootstrapIntervals(const std::vector<ConfigurationSample>& configurations, std::uint64_t seed = 1,
                                  int resamples = 2000);

// Intervals of the differences a - b, paired: `a` and `b` hold the same configurations in the same order
// (two methods on one suite), and each resample draws the same configurations for both. Throws
// std::invalid_argument if their sizes differ.
SuiteIntervals bootstrapDifference(const std::vector<ConfigurationSample>& a, const std::vector<ConfigurationSample>& b,
                                   std::uint64_t seed = 1, int resamples = 2000);

}  // namespace handover
