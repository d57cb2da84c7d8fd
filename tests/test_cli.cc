// The `handover` program: JSON output of fk, files written by render, exit code 2 on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/cli_runner.h"

namespace {

using Result = handover::testing::CliResult;
Result run(const std::string& args) { return handover::testing::runCli(args); }

TEST(Cli, FkPrintsPosesAsJson) {
  const Result r = run("fk --q 0,-0.7853981633974483,0,-2.356194490192345,0,1.5707963267948966,0.7853981633974483");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* frame : {"flange", "hand", "tcp"}) {
    ASSERT_TRUE(j.contains(frame)) << frame;
    EXPECT_EQ(j[frame]["pos"].size(), 3u);
    EXPECT_EQ(j[frame]["quat"].size(), 4u);
  }
  EXPECT_NEAR(j["tcp"]["pos"][2].get<double>(), j["flange"]["pos"][2].get<double>() - 0.1034, 1e-9);
  EXPECT_NEAR(j["flange"]["pos"][0].get<double>(), 0.307, 1e-3);
}

TEST(Cli, BadArgumentsExitWithCode2AndSayWhy) {
  struct Case {
    const char* args;
    const char* says;
  };
  for (const Case& c : {Case{"", "Usage: handover"}, Case{"nosuchcommand", "unknown command"},
                        Case{"fk", "--q is required"}, Case{"fk --q 1,2,3", "expected 7"},
                        Case{"fk --q 0,0,0,-1,0,1,nan", "not a finite number"},
                        Case{"fk --q 0,0,0,0,0,1,0", "joint 4"}, Case{"fk --q 0,0,0,-1,0,1,0 --bogus 1", "were not expected: 1 --bogus"},
                        Case{"fk --q 0,0,0,-1,0,1,0 --q 0,0,0,-1,0,1,0", "--q: At Most 1 required but received 2"},
                        Case{"render", "--out is required"},
                        Case{"render --out /tmp/x --width 0", "--width: Value 0 not in range 16 to 4096"},
                        Case{"render --out /tmp/handover_never_written --view 1,0,1,1,0,1", "must not sit on the point it looks at"},
                        Case{"render --out /tmp/handover_never_written --view 1,0,2,1,0,0", "must not look straight up or down"},
                        Case{"reach --target 0.5,0,0.3,0,1,0,0 --timeout nan", "--timeout: 'nan' is not a finite number"},
                        Case{"reach", "--target is required"},
                        Case{"reach --target 0.5,0,0.3,1,0,0", "expected 7"},
                        Case{"reach --target 2,0,0.3,1,0,0,0", "beyond the Panda's reach"},
                        Case{"reach --target 0.5,0,0.3,0,0,0,0", "quaternion"},
                        Case{"reach --target 0.5,0,0.3,0,1,0,0 --config /nonexistent.yaml", "/nonexistent.yaml"}}) {
    const Result r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << "\n" << r.out;
  }
}

TEST(Cli, RenderWritesColourDepthAndSegmentation) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handover_cli_render_test";
  std::filesystem::remove_all(dir);
  const Result r = run("render --out " + dir.string() + " --width 320 --height 180 --no-shadows");
  ASSERT_EQ(r.code, 0) << r.out;
  const cv::Mat color = cv::imread((dir / "color.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat depth = cv::imread((dir / "depth.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat seg = cv::imread((dir / "segmentation.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(color.empty());
  ASSERT_FALSE(depth.empty());
  ASSERT_FALSE(seg.empty());
  EXPECT_EQ(color.cols, 320);
  EXPECT_EQ(color.type(), CV_8UC3);
  EXPECT_EQ(depth.type(), CV_16UC1);
  // The centre pixel looks at the handover zone about a metre and a half away.
  const uint16_t mm = depth.at<uint16_t>(90, 160);
  EXPECT_GT(mm, 800);
  EXPECT_LT(mm, 3000);
  EXPECT_TRUE(std::filesystem::exists(dir / "camera.json"));
  std::filesystem::remove_all(dir);
}

// With a scenario, the human holds the object at the handover pose: both are in the image.
TEST(Cli, RenderScenarioShowsTheHumanHoldingTheObject) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handover_cli_render_scenario";
  std::filesystem::remove_all(dir);
  const std::string scenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_cracker_box_center_side.yaml";
  const Result r = run("render --scenario " + scenario + " --out " + dir.string() + " --width 320 --height 180 --no-shadows");
  ASSERT_EQ(r.code, 0) << r.out;
  const cv::Mat ids = cv::imread((dir / "segmentation_ids.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(ids.type(), CV_16UC1);
  std::ifstream in((dir / "camera.json").string());
  const nlohmann::json camera = nlohmann::json::parse(in);
  int object_pixels = 0, human_pixels = 0;
  for (int v = 0; v < ids.rows; ++v)
    for (int u = 0; u < ids.cols; ++u) {
      const int id = ids.at<uint16_t>(v, u);
      if (id == 0) continue;
      const std::string name = camera["geom_names"][std::to_string(id - 1)].get<std::string>();
      object_pixels += name.rfind("object_", 0) == 0;
      human_pixels += name.rfind("human_", 0) == 0;
    }
  EXPECT_GT(object_pixels, 100);
  EXPECT_GT(human_pixels, 100);
  std::filesystem::remove_all(dir);
}

TEST(Cli, MalformedScenarioExitsWithCode2NamingFileAndKey) {
  const std::filesystem::path bad = std::filesystem::temp_directory_path() / "handover_bad_scenario.yaml";
  std::ofstream(bad.string()) << "object: banana\nlocation: center\nwobble: 3\n";
  Result r = run("render --scenario " + bad.string() + " --out /tmp/handover_never_written");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(bad.string() + ": wobble: unknown key"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists("/tmp/handover_never_written")) << "nothing half-written";
  std::ofstream(bad.string()) << "object: banana\nholding: stem\nlocation: center\n";
  r = run("render --scenario " + bad.string() + " --out /tmp/handover_never_written");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(": holding: object 'banana' has no holding way 'stem'"), std::string::npos) << r.out;
  r = run("render --scenario /nonexistent/s.yaml --out /tmp/handover_never_written");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/s.yaml: cannot open file"), std::string::npos) << r.out;
  std::filesystem::remove(bad);
}

// Every sub-command lists its options and their defaults; `handover` alone and unknown commands exit 2.
TEST(Cli, EverySubcommandAnswersHelpWithItsOptions) {
  const std::map<std::string, std::vector<std::string>> expected = {
      {"run", {"--scenario", "--method", "--seed", "=1", "--out", "--record", "--config", "--perception", "{vision,oracle}", "--contact", "--reachability"}},
      {"bench", {"--suite", "--out", "--methods", "--trials", "--successes", "--jobs", "--config", "--perception", "--quiet"}},
      {"render", {"--out", "--scenario", "--view", "--width", "=1280", "--height", "=720", "--no-shadows"}},
      {"perceive", {"--scenario", "--out", "--at", "--width", "--height", "--config", "--execute"}},
      {"reach", {"--target", "--record", "--timeout", "=10", "--config"}},
      {"feasibility", {"--scenario", "--config"}},
      {"sweep", {"--spec", "--out", "--jobs", "--shard", "--merge", "--dry-run", "--quiet"}},
      {"video", {"--scenario", "--methods", "--out", "--seed", "--perception", "--config", "--width", "=640", "--height", "--jobs"}},
      {"reachability", {"--poses", "--out"}},
      {"contact-eval", {"--seed", "=1000", "--samples", "--out", "--model", "--probability", "--windows"}},
      {"example-object", {"--shape", "=mug", "--format", "=obj", "--holding", "--out"}},
      {"robot", {"--backend", "=mock", "--robot-ip", "--frames", "--method", "--out", "--config", "--speed-scale", "--dry-run", "--realtime", "--mock-object-width"}},
      {"fk", {"--q"}},
      {"config", {"--config"}}};
  for (const auto& [command, options] : expected) {
    const Result r = run(command + " --help");
    EXPECT_EQ(r.code, 0) << command << "\n" << r.out;
    EXPECT_NE(r.out.find("Usage: handover " + command), std::string::npos) << r.out;
    for (const std::string& o : options) EXPECT_NE(r.out.find(o), std::string::npos) << command << " --help lacks " << o << "\n" << r.out;
  }
  const Result top = run("--help");
  EXPECT_EQ(top.code, 0);
  for (const auto& [command, options] : expected) EXPECT_NE(top.out.find("  " + command + " "), std::string::npos) << command;
  EXPECT_NE(top.out.find("Exit codes: 0 success, 1 the handover failed"), std::string::npos) << top.out;
  const Result unknown = run("simulate --scenario x");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("unknown command 'simulate' (known: run, bench, sweep, video, render, perceive, reach, feasibility, reachability, contact-eval, example-object, robot, fk, config"), std::string::npos)
      << unknown.out;
}

TEST(Cli, RunAndBenchRejectUnknownNamesWithCode2) {
  const std::string scenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_banana_center_end.yaml";
  struct Case {
    std::string args, says;
  };
  for (const Case& c : {Case{"run --scenario " + scenario + " --method rrt", "unknown method (known: mpc, mpc-r, mpc-goalset, yang2021, yang2021-r, attractor, attractor-r)"},
                        Case{"run --method mpc", "--scenario is required"},
                        Case{"run --scenario " + scenario + " --method mpc --seed -4", "--seed: Value -4 not in range"},
                        Case{"run --scenario " + scenario + " --method mpc --perception camera", "--perception: camera not in {vision,oracle}"},
                        Case{"bench --suite everything --out /tmp/handover_never_written", "unknown suite (known: location, rotation, household, smoke, perception)"},
                        Case{"bench --suite smoke --methods mpc,foo --out /tmp/handover_never_written", "--methods: foo: unknown method"},
                        Case{"bench --suite smoke --methods mpc,yang2021,mpc --out /tmp/handover_never_written", "mpc named twice"},
                        Case{"bench --suite smoke --methods '' --out /tmp/handover_never_written", "no method named"},
                        Case{"bench --suite smoke", "--out is required"},
                        Case{"bench --suite smoke --out /tmp/handover_never_written --trials 2 --successes 3", "more than --trials 2"}}) {
    const Result r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << "\n" << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/handover_never_written"));
}

// Results that cannot be written: exit 3 with the path and the reason, before any episode is simulated.
TEST(Cli, AnUnwritableOutputFolderIsRefusedBeforeAnyWorkWithCode3) {
  const std::string scenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_banana_center_end.yaml";
  for (const std::string& args : std::vector<std::string>{"run --scenario " + scenario + " --method yang2021 --out /etc/hostname/episode",
                                  "bench --suite smoke --methods yang2021 --out /etc/hostname/suite",
                                  "render --out /etc/hostname/frames"}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 3) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("/etc/hostname/"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("success"), std::string::npos) << "simulated before failing: " << r.out;
  }
}

TEST(Cli, RunWritesEpisodeJson) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handover_cli_run";
  std::filesystem::remove_all(dir);
  const std::string scenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_cracker_box_center_bottom.yaml";
  const Result r = run("run --scenario " + scenario + " --method yang2021 --seed 2 --out " + dir.string() + " --record " +
                       (dir / "video" / "episode.mp4").string());
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(std::filesystem::exists(dir / "video" / "episode.mp4"));
  EXPECT_GT(std::filesystem::file_size(dir / "video" / "episode.mp4"), 20000u);
  EXPECT_NE(r.out.find("location_cracker_box_center_bottom yang2021 seed 2: success"), std::string::npos) << r.out;
  std::ifstream in((dir / "episode.json").string());
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"scenario", "method", "seed", "success", "failure", "approach_time_s", "total_time_s", "grasp_attempts",
                          "tcp_speed", "tcp_acc", "tcp_jerk", "min_hand_distance_m", "occluded_fraction", "compute"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"mean", "median", "p95", "max"}) EXPECT_TRUE(j["tcp_jerk"].contains(key)) << key;
  EXPECT_TRUE(j["failure"].is_null());
  EXPECT_TRUE(j["compute"].contains("grasp_generation"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, PerceiveWritesMasksCloudGraspsAndStageTimes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handover_cli_perceive";
  std::filesystem::remove_all(dir);
  const std::string scenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_banana_center_end.yaml";
  const Result r = run("perceive --scenario " + scenario + " --out " + dir.string() + " --width 480 --height 270");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"color.png", "depth.png", "segmentation_ids.png", "camera.json", "hand_mask.png", "object_mask.png",
                        "object_cloud.ply", "grasps.json", "perception.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // Masks: 8-bit, the frame's size, the hand and the object found.
  for (const char* mask : {"hand_mask.png", "object_mask.png"}) {
    const cv::Mat m = cv::imread((dir / mask).string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(m.type(), CV_8UC1) << mask;
    EXPECT_EQ(m.cols, 480);
    EXPECT_EQ(m.rows, 270);
    EXPECT_GT(cv::countNonZero(m), 50) << mask;
  }
  std::ifstream report((dir / "perception.json").string());
  const nlohmann::json j = nlohmann::json::parse(report);
  EXPECT_TRUE(j["hand_tracked"].get<bool>());
  EXPECT_GT(j["iou_hand"].get<double>(), 0.9);
  EXPECT_GT(j["iou_object"].get<double>(), 0.85);
  for (const char* stage : {"render_with_truth", "body_tracking", "segmentation", "point_cloud", "grasp_generation"})
    EXPECT_GE(j["ms"][stage].get<double>(), 0.0) << stage;
  std::ifstream grasps_in((dir / "grasps.json").string());
  const nlohmann::json grasps = nlohmann::json::parse(grasps_in)["grasps"];
  ASSERT_GT(grasps.size(), 0u);
  EXPECT_EQ(grasps.size(), j["grasps"].get<size_t>());
  for (const char* key : {"pose", "score", "width_m", "id"}) EXPECT_TRUE(grasps[0].contains(key)) << key;
  std::ifstream ply((dir / "object_cloud.ply").string());
  std::string first;
  std::getline(ply, first);
  EXPECT_EQ(first, "ply");
  EXPECT_EQ(run("perceive --out " + dir.string()).code, 2);
  EXPECT_EQ(run("perceive --scenario " + scenario + " --out " + dir.string() + " --at -1").code, 2);
  std::filesystem::remove_all(dir);
}

TEST(Cli, BenchResumesWithoutRedoingFinishedEpisodes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handover_cli_bench";
  std::filesystem::remove_all(dir);
  const std::string args = "bench --suite smoke --methods yang2021 --jobs 2 --quiet --out " + dir.string();
  Result r = run(args);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("2 episodes run, 0 reused"), std::string::npos) << r.out;
  const auto episode = dir / "episodes" / "location_pepper_bottle_center_lying" / "yang2021" / "seed_1.json";
  ASSERT_TRUE(std::filesystem::exists(episode));
  std::ofstream(episode.string()) << "{\"success\": true}\n";  // valid JSON, but not an episode
  r = run(args);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("1 episodes run, 1 reused"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("resume: redoing " + episode.string() + ": incomplete: /scenario: missing"), std::string::npos) << r.out;
  const nlohmann::json redone = nlohmann::json::parse(std::ifstream(episode.string()));
  EXPECT_EQ(redone["scenario"], "location_pepper_bottle_center_lying");
  EXPECT_EQ(redone["config_fingerprint"].get<std::string>().size(), 16u);
  // The jerk per task phase: the approach always moves; a handed-over object went through grasp and drop.
  const nlohmann::json& phases = redone["tcp_jerk_by_phase"];
  ASSERT_TRUE(phases["approach"].is_object()) << phases.dump();
  EXPECT_GT(phases["approach"]["samples"].get<int>(), 50);
  EXPECT_GE(phases["approach"]["median"].get<double>(), 0.0);
  if (redone["success"].get<bool>()) {
    for (const char* phase : {"grasp", "drop"}) EXPECT_GT(phases[phase]["samples"].get<int>(), 0) << phase;
  }
  // Another configuration in the same folder: refused before any episode, naming the folder.
  r = run(args + " --perception oracle");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(dir.string() + ": holds results of another configuration"), std::string::npos) << r.out;
  std::ifstream in((dir / "summary.csv").string());
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.rfind("method,configurations,episodes,successes,success_rate", 0), 0u) << header;
  EXPECT_EQ(row.rfind("yang2021,2,2,", 0), 0u) << row;
  // Both smoke configurations are feasible: every episode counts toward the rate over feasible ones.
  EXPECT_NE(header.find(",feasible_configurations,feasible_episodes,feasible_successes,success_rate_feasible,"
                        "human_contact_episodes,peak_contact_force_n"), std::string::npos) << header;
  EXPECT_NE(row.find(",2,2,"), row.rfind(",2,2,")) << row;
  const std::string last = ",tcp_jerk_approach_median_mean";
  EXPECT_EQ(header.substr(header.size() - last.size()), last) << header;
  EXPECT_NE(row.back(), ',') << row;  // the approach jerk of both episodes
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.md"));
  std::ifstream per((dir / "configurations.csv").string());
  std::getline(per, header);
  std::getline(per, row);
  EXPECT_EQ(header.substr(header.size() - 9), ",feasible") << header;
  EXPECT_EQ(row.substr(row.size() - 2), ",1") << row;
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

TEST(Cli, FeasibilitySaysWhetherAnyGraspCanBeReachedWithExitCode0Or1) {
  const std::string scenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_cracker_box_center_top.yaml";
  Result r = run("feasibility --scenario " + scenario);
  ASSERT_EQ(r.code, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scenario"], "location_cracker_box_center_top");
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_EQ(j["q_standoff"].size(), 7u);
  EXPECT_EQ(j["grasp_pose"].size(), 7u);
  // The same object held 1.2 m out: beyond the arm, every grasp (both flips) checked, exit 1.
  const std::filesystem::path far = std::filesystem::temp_directory_path() / "handover_cli_far.yaml";
  std::ofstream(far.string()) << "object: banana\nholding: middle\nhand_position: [1.2, 0.0, 0.35]\nseed: 3\n";
  r = run("feasibility --scenario " + far.string());
  ASSERT_EQ(r.code, 1) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_EQ(j["reason"], "no IK solution");
  EXPECT_EQ(j["grasp_poses_checked"].get<int>(), 2 * j["grasps"].get<int>());
  std::filesystem::remove(far);
}

TEST(Cli, ReachDrivesTheSimulatedPandaToThePoseAndRecordsAVideo) {
  const std::filesystem::path video = std::filesystem::temp_directory_path() / "handover_cli_reach_test.mp4";
  std::filesystem::remove(video);
  // 0.25 m forward, 0.2 m left and 0.15 m down from home, turned 0.5 rad about the TCP's axis.
  const Result r = run("reach --target 0.557,0.2,0.337,0,0.9689,0.2474,0 --record " + video.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["reached"].get<bool>());
  EXPECT_LT(j["time_s"].get<double>(), 5.0);
  EXPECT_LE(j["position_error_m"].get<double>(), 0.01);
  EXPECT_LT(j["angle_error_deg"].get<double>(), 5.0);
  ASSERT_TRUE(std::filesystem::exists(video));
  EXPECT_GT(std::filesystem::file_size(video), 10000u);
  std::filesystem::remove(video);
  // A pure translation (the home orientation), which only the line proposal gets the MPC started on.
  const Result t = run("reach --target 0.557,0.031,0.545,0,1,0,0 --timeout 5");
  ASSERT_EQ(t.code, 0) << t.out;
  EXPECT_LT(nlohmann::json::parse(t.out)["time_s"].get<double>(), 3.0) << t.out;
}

}  // namespace

namespace {

TEST(Cli, ExampleObjectWritesAMeshObjectAndABadMeshStopsARunBeforeAnythingIsWritten) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handover_cli_example_object";
  std::filesystem::remove_all(dir);
  const Result r = run("example-object --shape tool --format stl --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"tool.stl", "tool.yaml", "tool_handover.yaml"}) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_NE(r.out.find("convex pieces"), std::string::npos) << r.out;
  const Result shape = run("example-object --shape cube --out " + dir.string());
  EXPECT_EQ(shape.code, 2);
  EXPECT_NE(shape.out.find("unknown shape"), std::string::npos) << shape.out;
  // The object file names a mesh that is not there: exit 2 naming the object file, its key and the mesh.
  std::filesystem::remove(dir / "tool.stl");
  const std::filesystem::path out = dir / "run";
  const Result missing = run("run --scenario " + (dir / "tool_handover.yaml").string() + " --method mpc --out " + out.string());
  EXPECT_EQ(missing.code, 2) << missing.out;
  EXPECT_NE(missing.out.find((dir / "tool.yaml").string() + ": mesh: mesh file"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("not found"), std::string::npos) << missing.out;
  EXPECT_FALSE(std::filesystem::exists(out / "episode.json"));
}

}  // namespace
