// Stats: mean, median, p95 (linear interpolation between order statistics) and max.
#include <gtest/gtest.h>

#include "benchmarks/harness/stats.h"

namespace handover {
namespace {

TEST(Stats, EmptySampleIsAllZero) {
  const Stats s = summarize({});
  EXPECT_EQ(s.count, 0);
  EXPECT_EQ(s.mean, 0.0);
  EXPECT_EQ(s.median, 0.0);
  EXPECT_EQ(s.p95, 0.0);
  EXPECT_EQ(s.max, 0.0);
}

TEST(Stats, OneValueIsEveryStatistic) {
  const Stats s = summarize({2.5});
  EXPECT_EQ(s.count, 1);
  EXPECT_EQ(s.mean, 2.5);
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.p95, 2.5);
  EXPECT_EQ(s.max, 2.5);
}

TEST(Stats, PercentilesInterpolateBetweenOrderStatisticsOfTheSortedSample) {
  // 1..21 shuffled: median 11, p95 at position 0.95 * 20 = 19 -> 20, mean 11.
  std::vector<double> v;
  for (int i = 21; i >= 1; i -= 2) v.push_back(i);
  for (int i = 2; i <= 20; i += 2) v.push_back(i);
  const Stats s = summarize(v);
  EXPECT_EQ(s.count, 21);
  EXPECT_DOUBLE_EQ(s.mean, 11.0);
  EXPECT_DOUBLE_EQ(s.median, 11.0);
  EXPECT_DOUBLE_EQ(s.p95, 20.0);
  EXPECT_EQ(s.max, 21.0);
  // Even count: the median halfway between the middle two; p95 of {0, 10}: 9.5.
  EXPECT_DOUBLE_EQ(summarize({4, 1, 3, 2}).median, 2.5);
  EXPECT_DOUBLE_EQ(summarize({10, 0}).p95, 9.5);
}

}  // namespace
}  // namespace handover
