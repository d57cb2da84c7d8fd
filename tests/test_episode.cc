// Whole handover episodes: each method hands over on an easy scenario; the failure modes are named as
// the benchmark counts them; the same scenario, method and seed give the same episode.json.
#include <gtest/gtest.h>

#include "benchmarks/harness/episode_json.h"
#include "benchmarks/harness/suite.h"
#include "controller/common/scenes_dir.h"
#include "controller/pipeline/methods.h"
#include "controller/common/input_error.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

Scenario scenario(const std::string& yaml) { return loadScenarioText(yaml, "episode test", kScenes); }

const char* kEasy = "object: cracker_box\nholding: bottom\nlocation: center\nseed: 3\n";

class EveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethod, SucceedsOnAnEasyCentreHandover) {
  EpisodeConfig config;
  config.time_limit_s = 20;
  const EpisodeResult r = runEpisode(scenario(kEasy), GetParam(), 1, config);
  EXPECT_TRUE(r.success) << summaryLine(r) << "\n" << r.task_log;
  EXPECT_TRUE(r.failure.empty());
  EXPECT_GE(r.grasp_attempts, 1);
  EXPECT_GT(r.approach_time_s, 0.5);
  EXPECT_GT(r.total_time_s, r.approach_time_s);
  EXPECT_LT(r.total_time_s, 15);
  EXPECT_GT(r.min_hand_distance_m, 0.0);
  EXPECT_EQ(r.rejected_commands, 0);
  EXPECT_GT(r.tcp_speed.max, 0.05);
  EXPECT_LT(r.tcp_speed.max, 1.7);  // Franka's Cartesian limit
  EXPECT_GE(r.tcp_jerk.p95, r.tcp_jerk.median);
  bool released = false, held = false;
  for (const HandoverEvent& e : r.events) {
    released = released || e.type == HandoverEventType::kHumanReleased;
    held = held || e.type == HandoverEventType::kObjectHeldByRobot;
  }
  EXPECT_TRUE(released && held);
  std::printf("%s\n", summaryLine(r).c_str());
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod, ::testing::Values("mpc", "mpc-r", "mpc-goalset", "yang2021", "yang2021-r"));

TEST(EpisodeFailures, AWithdrawingHumanGivesTimeout) {
  EpisodeConfig config;
  config.time_limit_s = 8;
  const EpisodeResult r =
      runEpisode(scenario(std::string(kEasy) + "withdraw: {at_s: 2.2, duration_s: 0.8}\n"), "yang2021", 1, config);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, "timeout") << r.task_log;
  EXPECT_NEAR(r.sim_time_s, 8, 0.01);
}

TEST(EpisodeFailures, TheHumanTouchingTheRobotGivesHandContact) {
  // The human, holding the box from above, turns it half a turn while the robot approaches: the hand
  // swings into the gripper's way (an approach through the robot at home is refused when the scenario is
  // checked, so the robot has to be on its way). With no hand model (every radius 0: the robot does not
  // avoid the hand) the baseline meets it.
  EpisodeConfig config;
  config.time_limit_s = 8;
  config.pipeline.hand = {0.0, 0.0, 0.0, 0.0};
  const EpisodeResult r = runEpisode(
      scenario("object: cracker_box\nholding: top\nlocation: center\nrotate_deg: 180\nrotate_duration_s: 4\nseed: 3\n"),
      "yang2021", 1, config);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, "hand_contact") << r.task_log;
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.front().type, HandoverEventType::kRobotHumanContact);
  const nlohmann::json j = toJson(r);
  ASSERT_EQ(j["robot_human_contacts"].size(), 1u);
  EXPECT_GT(j["robot_human_contacts"][0]["peak_force_n"].get<double>(), 0.0);
  EXPECT_FALSE(j["robot_human_contacts"][0]["robot_links"].empty());
}

// The same turning hand with the hand model as shipped: the capsules on the tracked fingertip, thumb and
// forearm keep both baselines off it, where the palm sphere alone (the model before them) does not.
TEST(HandModel, TheCapsulesKeepTheBaselinesOffATurningHandThePalmSphereAloneDoesNot) {
  const Scenario turning =
      scenario("object: cracker_box\nholding: top\nlocation: center\nrotate_deg: 180\nrotate_duration_s: 4\nseed: 3\n");
  for (const std::string method : {"yang2021", "attractor"}) {
    EpisodeConfig config;
    config.time_limit_s = 8;
    EXPECT_TRUE(runEpisode(turning, method, 1, config).contacts.empty()) << method;
    config.pipeline.hand = {0.07, 0.0, 0.0, 0.0};
    const EpisodeResult palm_only = runEpisode(turning, method, 1, config);
    EXPECT_EQ(palm_only.failure, "hand_contact") << method;
  }
}

TEST(EpisodeFailures, LettingGoBeforeTheGripperClosesGivesObjectDrop) {
  EpisodeConfig config;
  config.time_limit_s = 8;
  const EpisodeResult r = runEpisode(scenario(std::string(kEasy) + "let_go_at_s: 2.5\n"), "yang2021", 1, config);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, "object_drop") << r.task_log;
  EXPECT_LT(r.sim_time_s, 4.0);
}

TEST(Episode, SameScenarioMethodAndSeedGiveTheSameEpisodeJson) {
  EpisodeConfig config;
  config.time_limit_s = 6;  // into the grasp: perception, selection, MPC and physics have all run
  const Scenario s = scenario("object: pepper_bottle\nholding: lying\nlocation: left\nseed: 5\n");
  const std::string a = toJson(runEpisode(s, "mpc", 2, config), false).dump();
  const std::string b = toJson(runEpisode(s, "mpc", 2, config), false).dump();
  EXPECT_EQ(a, b);
  const std::string c = toJson(runEpisode(s, "mpc", 3, config), false).dump();
  EXPECT_NE(a, c) << "the seed changes the episode";
}

TEST(Episode, EveryShippedScenarioIsClearOfTheRobotAtHomeAndAPoseInsideItIsRefused) {
  for (const std::string& path : suiteScenarios("perception", scenesDir()))  // every shipped scenario
    EXPECT_NO_THROW(checkScenarioClearOfRobot(loadScenario(path, scenesDir()))) << path;
  auto refusal = [](const Scenario& s) -> std::pair<std::string, std::string> {  // key, reason
    try {
      checkScenarioClearOfRobot(s);
    } catch (const InputError& e) {
      return {e.key(), e.reason()};
    }
    return {"", "accepted"};
  };
  const Scenario inside = scenario("object: cracker_box\nholding: bottom\nhand_position: [0.40, 0.0, 0.48]\n");
  const auto [key, reason] = refusal(inside);
  EXPECT_EQ(key, "hand_position");
  EXPECT_NE(reason.find("puts the human's hand into panda_"), std::string::npos) << reason;
  EXPECT_THROW(runEpisode(inside, "mpc", 1, EpisodeConfig{}), InputError);  // before any simulation
  EXPECT_EQ(refusal(scenario("object: cracker_box\nholding: bottom\nlocation: center\nrest_position: [0.35, 0.0, 0.50]\n")).first,
            "rest_position");
  // Both ends clear, the straight approach between them through the robot's hand.
  const Scenario across = scenario("object: cracker_box\nholding: bottom\nhand_position: [0.42, -0.25, 0.55]\n"
                                   "rest_position: [0.42, 0.25, 0.55]\n");
  const auto [across_key, across_reason] = refusal(across);
  EXPECT_EQ(across_key, "approach");
  EXPECT_NE(across_reason.find("of the robot at home at "), std::string::npos) << across_reason;
  // At rest (the approach starts at 1 s) the banana, held at its middle, hangs into the table top.
  const auto [low_key, low_reason] = refusal(scenario("object: banana\nlocation: center\nrest_position: [1.0, -0.2, 0.06]\n"
                                                      "approach: {start_s: 1.0, duration_s: 1.0}\n"));
  EXPECT_EQ(low_key, "rest_position");
  EXPECT_NE(low_reason.find("into the table top at 0.00 s"), std::string::npos) << low_reason;
}

TEST(Episode, UnknownMethodIsAnInputError) {
  EXPECT_THROW(runEpisode(scenario(kEasy), "rrt", 1, EpisodeConfig{}), InputError);
  try {
    methodByName("mpc_r");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mpc, mpc-r, mpc-goalset, yang2021, yang2021-r"), std::string::npos);
  }
}

}  // namespace
}  // namespace handover
