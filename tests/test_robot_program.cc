// `handover robot` on the mock backend, fed the frames a simulated episode recorded: the same task
// sequence as the simulated episode; a dry run moves nothing; a speed scale bounds the joints' speeds;
// bad recordings are refused with the file and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/cli_runner.h"

namespace handover {
namespace {

namespace fs = std::filesystem;
using testing::runCli;

const std::string kScenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_banana_center_middle.yaml";

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The first time each state was entered, from a task log ("t state" lines).
std::map<std::string, double> firstEntries(const std::string& log) {
  std::map<std::string, double> first;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    double t;
    std::string state, more;
    if (words >> t >> state && !(words >> more) && !first.count(state)) first[state] = t;
  }
  return first;
}

class RobotProgram : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("handover_robot_program_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    const auto r = runCli("run --scenario " + kScenario + " --method mpc --out " + (dir_ / "sim").string() + " --record-frames " +
                          (dir_ / "frames").string());
    sim_code_ = r.code;
    sim_out_ = r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  // `expected_codes`: the exit codes the run may end with (0 done, 1 time limit).
  static nlohmann::json robot(const std::string& name, const std::string& extra, std::set<int> expected_codes) {
    const fs::path out = dir_ / name;
    const auto r = runCli("robot --backend mock --frames " + (dir_ / "frames").string() + " --method mpc --out " + out.string() + " " + extra);
    EXPECT_TRUE(expected_codes.count(r.code)) << r.code << ": " << r.out;
    return readJson(out / "episode.json");
  }
  static fs::path dir_;
  static int sim_code_;
  static std::string sim_out_;
};
fs::path RobotProgram::dir_;
int RobotProgram::sim_code_ = -1;
std::string RobotProgram::sim_out_;

TEST_F(RobotProgram, ReplayedFramesGiveTheSimulatedTaskSequence) {
  ASSERT_EQ(sim_code_, 0) << sim_out_;
  const nlohmann::json index = readJson(dir_ / "frames" / "index.json");
  EXPECT_GT(index["frames"].size(), 50u);  // 9 Hz over the episode
  EXPECT_GT(index["hands"].size(), 80u);   // 15 Hz
  ASSERT_TRUE(index["scene"].contains("table"));

  // The object between the fingers is 3 cm wide, so the mock's grasp holds and the task runs to its end.
  const nlohmann::json robot_run = robot("replay", "--mock-object-width 0.03", {0});
  EXPECT_EQ(robot_run["outcome"], "done");
  EXPECT_EQ(robot_run["rejected_commands"], 0);
  EXPECT_EQ(robot_run["late_plan_steps"], 0);  // lockstep
  EXPECT_EQ(robot_run["frames_segmented"].get<size_t>(), index["frames"].size());
  const auto sim = firstEntries(readJson(dir_ / "sim" / "episode.json")["task_log"]);
  const auto replay = firstEntries(robot_run["task_log"]);
  for (const char* state : {"approach", "grasp_forward"}) {
    ASSERT_TRUE(sim.count(state) && replay.count(state)) << state << "\n" << robot_run["task_log"];
    EXPECT_NEAR(replay.at(state), sim.at(state), 0.25) << state;
  }
  for (const char* state : {"grasp_close", "grasp_retreat", "drop_to_place", "drop_open", "done"})
    EXPECT_TRUE(replay.count(state)) << state << "\n" << robot_run["task_log"];
  std::ifstream log(dir_ / "replay" / "robot.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("recording: scenario location_banana_center_middle, method mpc"), std::string::npos) << text;
  EXPECT_NE(text.find("stopping (done)"), std::string::npos) << text;
}

TEST_F(RobotProgram, DryRunValidatesCommandsButMovesNothing) {
  ASSERT_EQ(sim_code_, 0) << sim_out_;
  const nlohmann::json j = robot("dry", "--dry-run --mock-object-width 0.03", {1});
  EXPECT_TRUE(j["dry_run"].get<bool>());
  EXPECT_EQ(j["max_joint_travel_rad"].get<double>(), 0.0);
  EXPECT_EQ(j["peak_tcp_speed"].get<double>(), 0.0);
  EXPECT_EQ(j["rejected_commands"], 0);
  // The pipeline ran on the commanded state: it saw the hand and set off toward it.
  EXPECT_TRUE(firstEntries(j["task_log"]).count("approach")) << j["task_log"];
  EXPECT_EQ(j["outcome"], "time_limit");
}

// At half speed the limits the commands are checked against are halved (velocity; acceleration and jerk
// by its square and cube): no joint goes faster than half its full-speed limit, where at full speed the
// same replay takes joints past it. (The replayed human does not wait: at half speed the robot is too
// slow for this recording's handover, so only the speeds are compared.)
TEST_F(RobotProgram, SpeedScaleBoundsTheJointSpeeds) {
  ASSERT_EQ(sim_code_, 0) << sim_out_;
  const nlohmann::json full = robot("full", "--mock-object-width 0.03", {0});
  // At half speed the replayed human does not wait: whether the handover is done in time is not the point.
  const nlohmann::json half = robot("half", "--mock-object-width 0.03 --speed-scale 0.5", {0, 1});
  EXPECT_GT(full["peak_joint_speed_fraction"].get<double>(), 0.5);
  EXPECT_LE(half["peak_joint_speed_fraction"].get<double>(), 0.5 + 1e-9);
  EXPECT_GT(half["peak_joint_speed_fraction"].get<double>(), 0.3);  // it did move
  EXPECT_EQ(half["rejected_commands"], 0);
  EXPECT_EQ(half["speed_scale"].get<double>(), 0.5);
}

TEST(RobotProgramInput, BadRecordingsAndOptionsExit2NamingTheProblem) {
  const fs::path dir = fs::temp_directory_path() / ("handover_robot_bad_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  auto robot = [&](const std::string& extra) {
    return runCli("robot --frames " + dir.string() + " --method mpc --out " + (dir / "out").string() + " " + extra);
  };
  auto r = robot("");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find((dir / "index.json").string() + ": missing or unreadable"), std::string::npos) << r.out;

  auto index = [&](const std::string& text) { std::ofstream(dir / "index.json") << text; };
  index(R"({"format": "handover-frames", "version": 2, "scene": {}, "frames": [], "hands": []})");
  r = robot("");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("index.json: version: must be 1"), std::string::npos) << r.out;

  const std::string frame = R"({"file": "frames/000000.rgbd", "time_s": 0.5, "intrinsics": {"width": 4, "height": 2, "fx": 2, "fy": 2, "cx": 2, "cy": 1},
     "T_base_camera": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "valid": [0, 0, 4, 2], "q": [0,0,0,0,0,0,0], "gripper_width": 0.08})";
  index(R"({"format": "handover-frames", "version": 1, "scene": {}, "frames": [], "hands": [{"time_s": 1, "available_s": 0.5, "tracked": true, "palm": [0,0,0]}]})");
  r = robot("");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("index.json: hands[0].available_s: before the hand's capture time"), std::string::npos) << r.out;

  std::string bad_valid = frame;
  bad_valid.replace(bad_valid.find("[0, 0, 4, 2]"), 12, "[0, 0, 5, 2]");
  index(R"({"format": "handover-frames", "version": 1, "scene": {}, "frames": [)" + bad_valid + R"(], "hands": []})");
  r = robot("");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("index.json: frames[0].valid: must be a non-empty rectangle inside the image"), std::string::npos) << r.out;

  // A frame file shorter than its pixels: found when it is read, still exit 2, nothing written.
  index(R"({"format": "handover-frames", "version": 1, "scene": {}, "frames": [)" + frame + R"(], "hands": []})");
  std::ofstream(dir / "frames" / "000000.rgbd", std::ios::binary) << std::string("RGBD\1\0\0\0\4\0\0\0\2\0\0\0", 16) << "short";
  r = robot("");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("000000.rgbd: size: truncated or too long for its pixels"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "episode.json"));

  r = robot("--speed-scale 1.5");
  EXPECT_EQ(r.code, 2);
  r = robot("--backend libfranka");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--backend libfranka needs --robot-ip"), std::string::npos) << r.out;
  r = runCli("run --scenario " + kScenario + " --method mpc --perception oracle --record-frames " + (dir / "rec").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--record-frames needs --perception vision"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace handover
