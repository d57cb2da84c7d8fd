// HandoverSim's protocol (--protocol handoversim): its success rule, its timeout, its times, its table.
#include <gtest/gtest.h>

#include "benchmarks/harness/episode_json.h"
#include "benchmarks/harness/handoversim_success.h"
#include "benchmarks/harness/handoversim_summary.h"
#include "controller/common/scenes_dir.h"

namespace handover {
namespace {

TEST(HandoverSimSuccess, HoldsForTheHoldTimeReleasedWithBothFingersNearTheGoal) {
  HandoverSimConfig c;  // 0.15 m, 0.1 s
  const Eigen::Vector3d goal(0.3, -0.45, 0.3), near = goal + Eigen::Vector3d(0.1, 0.1, 0), far = goal + Eigen::Vector3d(0.11, 0.11, 0);
  HandoverSimSuccess s(c, goal);
  double t = 0;
  for (; t < 0.0995; t += 0.001) EXPECT_FALSE(s.update(t, true, true, near)) << t;
  EXPECT_TRUE(s.update(0.1, true, true, near));
  // Each condition broken for one step restarts the hold.
  for (int broken = 0; broken < 3; ++broken) {
    HandoverSimSuccess r(c, goal);
    for (int i = 0; i < 50; ++i) r.update(i * 0.001, true, true, near);
    EXPECT_FALSE(r.update(0.05, broken != 0, broken != 1, broken == 2 ? far : near));
    int i = 51;
    while (i < 300 && !r.update(i * 0.001, true, true, near)) ++i;
    EXPECT_EQ(i, 151) << "0.1 s after the break, not after the first step";
  }
}

Scenario easy() {
  return loadScenarioText("object: cracker_box\nholding: bottom\nlocation: center\nseed: 3\n", "handoversim test", scenesDir());
}

TEST(HandoverSimProtocol, SucceedsNearTheGoalBeforePlacingAndReportsItsTimes) {
  EpisodeConfig paper;
  paper.perception = "oracle";
  EpisodeConfig hs = paper;
  hs.protocol = "handoversim";
  const EpisodeResult placed = runEpisode(easy(), "yang2021", 1, paper);
  const EpisodeResult r = runEpisode(easy(), "yang2021", 1, hs);
  ASSERT_TRUE(placed.success) << summaryLine(placed);
  ASSERT_TRUE(r.success) << summaryLine(r) << "\n" << r.task_log;
  EXPECT_EQ(r.protocol, "handoversim");
  // Success once carried within 0.15 m of the place position, before the gripper opens there.
  EXPECT_LT(r.sim_time_s, placed.sim_time_s - 0.3);
  EXPECT_EQ(r.task_log.find("drop_open"), std::string::npos) << r.task_log;
  EXPECT_DOUBLE_EQ(r.execution_time_s, r.sim_time_s);
  EXPECT_LT(placed.execution_time_s, 0) << "no execution time under the paper's protocol";
  EXPECT_GT(r.planning_time_s, 0);
  EXPECT_LT(r.planning_time_s, r.wall_time_s);
  const nlohmann::json j = toJson(r);
  EXPECT_EQ(j["protocol"], "handoversim");
  EXPECT_DOUBLE_EQ(j["execution_time_s"].get<double>(), r.sim_time_s);
  EXPECT_TRUE(j.contains("planning_time_s"));
  EXPECT_FALSE(toJson(r, false).contains("planning_time_s")) << "wall clock: only with timing";
}

TEST(HandoverSimProtocol, TimesOutAtItsOwnLimitWithoutANoGraspFailure) {
  EpisodeConfig c;
  c.perception = "oracle";
  c.protocol = "handoversim";
  c.handoversim.time_limit_s = 5;  // the robot takes ~6 s to bring it to the goal
  c.no_grasp_s = 0.1;              // would fail the paper's protocol at once; HandoverSim has no such failure
  const EpisodeResult r = runEpisode(easy(), "yang2021", 1, c);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, "timeout");
  EXPECT_NEAR(r.sim_time_s, 5.0, 0.01);
}

TEST(HandoverSimSummary, RowsHoldTheSharesAndTheMeanTimes) {
  std::vector<nlohmann::json> e = {
      {{"success", true}, {"failure", nullptr}, {"execution_time_s", 4.0}, {"planning_time_s", 0.2}},
      {{"success", true}, {"failure", nullptr}, {"execution_time_s", 6.0}, {"planning_time_s", 0.4}},
      {{"success", false}, {"failure", "timeout"}, {"execution_time_s", nullptr}, {"planning_time_s", 1.0}},
      {{"success", false}, {"failure", "hand_contact"}, {"execution_time_s", nullptr}, {"planning_time_s", 1.0}}};
  std::map<std::string, std::vector<const nlohmann::json*>> by = {{"mpc", {&e[0], &e[1], &e[2], &e[3]}}};
  const std::string md = handoverSimSection({"mpc", "yang2021"}, by);
  EXPECT_NE(md.find("| mpc | 50.0% (2/4) | 5.00 | 0.300 | 5.30 | 25.0% | 0.0% | 25.0% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Yang et al. 2021, HandoverSim s0 (published) | 64.6% | 4.86 | 0.04 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| yang2021 |"), std::string::npos) << "no row for a method without episodes";
}

}  // namespace
}  // namespace handover
