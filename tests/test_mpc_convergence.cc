// The MPC converges where it used to stall (oracle perception, whole episodes): location_pepper_bottle_center_cap
// and location_cracker_box_center_top timed out with zero grasp attempts for mpc (their grasps' standoffs
// reachable only in another branch of the arm's configurations), and two scenarios of our own with the
// cracker box held low by its top and turned 45 degrees. With the branch guide off, one of them stalls again.
// rotation_banana stalled with its wrist turned 60-75 degrees off while the settling term hinged on the
// goal's position alone (goal_velocity_cost.h). location_pepper_bottle_right_cap held 1-2 cm from the
// standoff and 70-78 degrees off it while IK reached the goal only 2 rad away (branch_guide.h's stall rule).
#include <gtest/gtest.h>

#include "benchmarks/harness/episode_json.h"
#include "benchmarks/harness/suite.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

EpisodeConfig oracle() {
  EpisodeConfig c;
  c.perception = "oracle";
  return c;
}

struct Case {
  const char* name;
  const char* yaml;       // a scenario file's text, or empty for the shipped one of that name
  const char* method;
  double approach_s;      // measured on an AMD Zen 5 (another SIMD width samples otherwise)
  double limit_s = 10.0;  // it converges within this of the hand's arrival (the stalls ran into the 25 s timeout)
  int seed = 1;
};

class Converges : public ::testing::TestWithParam<Case> {};

TEST_P(Converges, WithinTheStatedApproachTime) {
  const Case& c = GetParam();
  const Scenario s = *c.yaml ? loadScenarioText(c.yaml, c.name, kScenes)
                             : loadScenario(kScenes + "/scenarios/" + c.name + ".yaml", kScenes);
  // The approach is under test, not the place: the episode may run past the suites' 25 s (on the portable
  // build the right cap's 13.3 s approach left its 5-6 s place unfinished at 25 s, at 626ff30).
  EpisodeConfig config = oracle();
  config.time_limit_s = 40;
  const EpisodeResult r = runEpisode(s, c.method, c.seed, config);
  EXPECT_TRUE(r.success) << summaryLine(r) << "\n" << r.task_log;
  EXPECT_EQ(r.grasp_attempts, 1) << r.task_log;
  EXPECT_LE(r.approach_time_s, c.limit_s) << summaryLine(r) << " (measured: " << c.approach_s << " s)";
  std::printf("%s\n", summaryLine(r).c_str());
}

constexpr const char* kTopCentre45 = "object: cracker_box\nholding: top\nlocation: center\nrotate_deg: 45\nseed: 11\n";
constexpr const char* kTopLeft45 = "object: cracker_box\nholding: top\nlocation: left\nrotate_deg: 45\nseed: 15\n";

INSTANTIATE_TEST_SUITE_P(
    StallCases, Converges,
    // approach_s as measured after fec0f4d (the closed fingers' clearance)
    ::testing::Values(Case{"location_pepper_bottle_center_cap", "", "mpc", 7.45},
                      Case{"location_cracker_box_center_top", "", "mpc", 6.49},
                      Case{"location_pepper_bottle_center_cap", "", "mpc-goalset", 7.56},  // 9.09 with branch_guide.line_check
                      Case{"top_centre_turned_45", kTopCentre45, "mpc", 6.72},  // 14.11 s without the guide
                      Case{"top_left_turned_45", kTopLeft45, "mpc", 7.91},
                      Case{"rotation_banana", "", "mpc", 4.04},  // timed out with the settling hinge on position alone
                      // the guide's stall rule waits stall_s (2 s) before its detour
                      // (10.57 s at 626ff30; 15.07 s on the portable build then, whose SIMD width samples otherwise)
                      Case{"location_pepper_bottle_right_cap", "", "mpc", 15.46, 17.0},  // IK reached it only 2 rad away
                      // The suites' one zero-attempt timeout at 1dcc66e: chasing goal-set members that came
                      // and went left the arm above the hand, where every detour's joint line crossed the
                      // camera's view of it. Detours by home (branch_guide.line_check) took it at 12.21 s
                      // (test_branch_guide); since the closed fingers' clearance (fec0f4d) those members,
                      // too near the little finger closed, are not offered, and it goes straight in.
                      Case{"location_banana_right_below", "", "mpc-goalset", 4.81, 10.0, 2}),
    [](const ::testing::TestParamInfo<Case>& i) {
      std::string n = std::string(i.param.name) + "_" + i.param.method;
      if (i.param.seed != 1) n += "_seed" + std::to_string(i.param.seed);
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(Converges, WithoutTheBranchGuideTheTurnedTopGraspStalls) {
  EpisodeConfig c = oracle();
  c.pipeline.branch_guide.enabled = false;
  const EpisodeResult r = runEpisode(loadScenarioText(kTopLeft45, "top_left_turned_45", kScenes), "mpc", 1, c);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, "timeout");
  EXPECT_EQ(r.grasp_attempts, 0);
}

// The settling term hinged on the goal's position alone held the TCP 2-4 cm from the standoff with 60-75
// degrees of wrist still to turn until the stall watch gave the grasp up, grasp after grasp (with the guide's stall rule
// off: the rule, on, sends the arm to a configuration at the goal after 2 s and the banana is taken).
// Measured with the oracle offering only what passes its checks each update (forget_after 1): keeping its
// grasps (3, the default) the banana is taken even so (approach 6.78 s), the stall there partly the
// target's flicker.
TEST(Converges, WithTheSettlingHingeOnPositionAloneTheTurnedBananaStalls) {
  EpisodeConfig c = oracle();
  c.oracle.forget_after = 1;
  c.pipeline.costs.goal_velocity.params.angle_radius_deg = 180;
  c.pipeline.branch_guide.stall_s = 60;  // the guide's stall rule, which rescues it too, off
  const EpisodeResult r = runEpisode(loadScenario(kScenes + "/scenarios/rotation_banana.yaml", kScenes), "mpc", 1, c);
  // It stalls on grasp after grasp (a timeout at 094380e; at the grouped weight sums, whose rounding
  // differs, two "no closer" give-ups and a third grasp taken at 13.77 s): never within the 10 s the
  // convergence cases above must meet (4.04 s with the hinge on the orientation too).
  EXPECT_TRUE(!r.success || r.approach_time_s > 10.0) << summaryLine(r) << "\n" << r.task_log;
  EXPECT_NE(r.task_log.find("no closer in"), std::string::npos) << r.task_log;
}

// Without the guide's stall rule the arm holds 70-78 degrees off the right cap's standoff until the timeout
// (with no attempt on the native AVX-512 build; the portable build's other sampling makes one, late).
// Measured with the oracle offering only the grasps that pass its checks in each update (forget_after 1);
// keeping them through 2 or 7 failed updates (3, 8) it stalls the same way on the native build.
TEST(Converges, WithoutTheStallRuleAndWithFlickeringGraspsTheRightCapStalls) {
  EpisodeConfig c = oracle();
  c.pipeline.branch_guide.stall_s = 60;
  c.oracle.forget_after = 1;
  const EpisodeResult r = runEpisode(loadScenario(kScenes + "/scenarios/location_pepper_bottle_right_cap.yaml", kScenes), "mpc", 1, c);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, "timeout");
  EXPECT_LE(r.grasp_attempts, 1);
}

}  // namespace
}  // namespace handover
