// The suite's 95% intervals: a percentile bootstrap over configurations, paired between methods.
#include <gtest/gtest.h>

#include <stdexcept>

#include "benchmarks/harness/bootstrap.h"

namespace handover {
namespace {

ConfigurationSample config(int episodes, int successes, double approach) {
  ConfigurationSample c;
  c.episodes = episodes;
  c.successes = successes;
  c.approach_s.assign(successes, approach);
  c.total_s.assign(successes, approach + 1.5);
  return c;
}

TEST(Bootstrap, IdenticalConfigurationsGiveAPointInterval) {
  const std::vector<ConfigurationSample> same(12, config(4, 3, 2.0));
  const SuiteIntervals i = bootstrapIntervals(same);
  EXPECT_DOUBLE_EQ(i.success_rate.low, 0.75);
  EXPECT_DOUBLE_EQ(i.success_rate.high, 0.75);
  EXPECT_DOUBLE_EQ(i.approach_mean_s.low, 2.0);
  EXPECT_DOUBLE_EQ(i.total_mean_s.high, 3.5);
}

TEST(Bootstrap, TheIntervalHoldsTheEstimateAndNarrowsWithMoreConfigurations) {
  // Half the configurations always succeed at 2 s, half succeed once in 4 trials at 6 s.
  std::vector<ConfigurationSample> few, many;
  for (int i = 0; i < 10; ++i) few.push_back(i % 2 ? config(3, 3, 2.0) : config(4, 1, 6.0));
  for (int k = 0; k < 9; ++k) many.insert(many.end(), few.begin(), few.end());
  const SuiteFigures f = pooledFigures(few);
  EXPECT_NEAR(f.success_rate, 20.0 / 35.0, 1e-12);
  EXPECT_NEAR(f.approach_mean_s, (15 * 2.0 + 5 * 6.0) / 20, 1e-12);
  const SuiteIntervals a = bootstrapIntervals(few), b = bootstrapIntervals(many);
  EXPECT_LT(a.success_rate.low, f.success_rate);
  EXPECT_GT(a.success_rate.high, f.success_rate);
  EXPECT_LT(a.approach_mean_s.low, f.approach_mean_s);
  EXPECT_GT(a.approach_mean_s.high, f.approach_mean_s);
  // Nine times the configurations: about a third of the width (1 / sqrt(9)).
  const double ratio = (b.success_rate.high - b.success_rate.low) / (a.success_rate.high - a.success_rate.low);
  EXPECT_GT(ratio, 0.22);
  EXPECT_LT(ratio, 0.45);
}

TEST(Bootstrap, TheDifferenceIsPairedByConfiguration) {
  // b is a with every time 1 s longer; the configurations' own times spread from 1 to 12 s. Paired, the
  // difference is exactly -1 s in every resample; unpaired it would spread over seconds.
  std::vector<ConfigurationSample> a, b;
  for (int i = 0; i < 12; ++i) {
    a.push_back(config(3, 3, 1.0 + i));
    b.push_back(config(3, 3, 2.0 + i));
  }
  const SuiteIntervals d = bootstrapDifference(a, b);
  EXPECT_NEAR(d.approach_mean_s.low, -1.0, 1e-9);
  EXPECT_NEAR(d.approach_mean_s.high, -1.0, 1e-9);
  EXPECT_NEAR(d.success_rate.low, 0.0, 1e-12);
  EXPECT_NEAR(d.success_rate.high, 0.0, 1e-12);
  b.pop_back();
  EXPECT_THROW(bootstrapDifference(a, b), std::invalid_argument);
}

TEST(Bootstrap, SeededAndEmptyWithoutValues) {
  std::vector<ConfigurationSample> v;
  for (int i = 0; i < 8; ++i) v.push_back(config(4, i % 4, 1.0 + 0.5 * i));
  const SuiteIntervals x = bootstrapIntervals(v, 7), y = bootstrapIntervals(v, 7), z = bootstrapIntervals(v, 8);
  EXPECT_EQ(x.success_rate.low, y.success_rate.low);
  EXPECT_EQ(x.approach_mean_s.high, y.approach_mean_s.high);
  EXPECT_TRUE(x.approach_mean_s.low != z.approach_mean_s.low || x.approach_mean_s.high != z.approach_mean_s.high);
  const SuiteIntervals none = bootstrapIntervals({});
  EXPECT_TRUE(std::isnan(none.success_rate.low));
  const SuiteIntervals failures = bootstrapIntervals(std::vector<ConfigurationSample>(5, config(4, 0, 0)));
  EXPECT_DOUBLE_EQ(failures.success_rate.high, 0.0);
  EXPECT_TRUE(std::isnan(failures.approach_mean_s.low));
}

}  // namespace
}  // namespace handover
