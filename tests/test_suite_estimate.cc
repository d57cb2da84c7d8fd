// The estimate `bench` prints before a suite: episodes left and minutes on this machine.
#include <gtest/gtest.h>

#include "benchmarks/harness/suite_estimate.h"

namespace handover {
namespace {

TEST(SuiteEstimate, CountsTheEpisodesLeftAndSpreadsThemOverTheJobs) {
  const EpisodeCost cost{2000, 12};  // 12 s episodes at 2000 steps per simulated second: 24000 steps each
  const std::vector<ConfigurationLeft> left = {{3, 4}, {3, 4}, {0, 0}, {1, 2}};
  const SuiteEstimate one = estimateSuite(left, cost, 1, 25e-6);  // 0.6 s per episode
  EXPECT_EQ(one.episodes_min, 7);
  EXPECT_EQ(one.episodes_max, 10);
  EXPECT_NEAR(one.minutes_min, 7 * 0.6 / 60, 1e-12);
  EXPECT_NEAR(one.minutes_max, 10 * 0.6 / 60, 1e-12);
  const SuiteEstimate two = estimateSuite(left, cost, 2, 25e-6);
  EXPECT_NEAR(two.minutes_max, 5 * 0.6 / 60, 1e-12);
  // More jobs than configurations: the longest configuration's trials, one after another, decide.
  const SuiteEstimate many = estimateSuite(left, cost, 16, 25e-6);
  EXPECT_NEAR(many.minutes_max, 4 * 0.6 / 60, 1e-12);
  const SuiteEstimate big = estimateSuite(std::vector<ConfigurationLeft>(100, {3, 4}), cost, 2, 25e-6);
  EXPECT_EQ(describe(big, 2, 25e-6), "estimate: 300-400 episodes, about 1.5-2.0 minutes with 2 jobs (yardstick step 25 us on this machine)");
  EXPECT_EQ(describe(two, 2, 25e-6).rfind("estimate: 7-10 episodes, about 2-3 s with 2 jobs (yardstick step 25 us on this machine)", 0), 0u)
      << describe(two, 2, 25e-6);
}

TEST(SuiteEstimate, VisionEpisodesCostMoreThanOracleOnes) {
  EXPECT_GT(episodeCost("vision").yardstick_steps_per_sim_s, episodeCost("oracle").yardstick_steps_per_sim_s);
  EXPECT_GT(episodeCost("oracle").sim_s_per_episode, 1.0);
}

}  // namespace
}  // namespace handover
