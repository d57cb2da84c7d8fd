// `handover sweep`: a sharded sweep merges into the unsharded one; a malformed spec exits 2 naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "benchmarks/harness/sweep_spec.h"
#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using Result = handover::testing::CliResult;
Result run(const std::string& args) { return handover::testing::runCli(args); }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("handover_sweep_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path spec(const std::string& text) {
    const fs::path p = dir_ / "spec.yaml";
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

// Two grid points x one seed of the baseline (oracle perception): two short episodes each way, so one of
// three shards is empty.
const char* kSpec =
    "scenarios: [location_pepper_bottle_center_lying]\n"
    "methods: [yang2021]\n"
    "seeds: [1]\n"
    "perception: oracle\n"
    "grid:\n"
    "  rmpflow.max_speed: [0.2, 0.29]\n";

TEST_F(SweepCli, ShardsMergeIntoTheUnshardedSweep) {
  const fs::path s = spec(kSpec), whole = dir_ / "whole", sharded = dir_ / "sharded";
  Result r = run("sweep --quiet --jobs 2 --spec " + s.string() + " --out " + whole.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("2 grid points, 2 episodes (2 run, 0 reused)"), std::string::npos) << r.out;
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    r = run("sweep --quiet --jobs 2 --spec " + s.string() + " --out " + sharded.string() + " --shard " + shard);
    ASSERT_EQ(r.code, 0) << shard << "\n" << r.out;
  }
  EXPECT_NE(read(sharded / "sweep.shard-1-of-3.csv").find(",rmpflow.max_speed,"), std::string::npos);
  const std::string empty_shard = read(sharded / "sweep.shard-3-of-3.csv");
  EXPECT_EQ(std::count(empty_shard.begin(), empty_shard.end(), '\n'), 1) << "shard 3 of 3 has no rows, a header only";
  r = run("sweep --quiet --merge --spec " + s.string() + " --out " + sharded.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("(0 run, 2 reused)"), std::string::npos) << r.out;
  const std::string csv = read(whole / "sweep.csv");
  r = run("sweep --dry-run --spec " + s.string() + " --out " + sharded.string());
  EXPECT_NE(r.out.find("2 episodes: 0 to run, 2 done"), std::string::npos) << r.out;
  EXPECT_EQ(csv, read(sharded / "sweep.csv"));
  // A header and one row per grid point, the grid key's value in its column.
  std::istringstream lines(csv);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u) << csv;
  EXPECT_EQ(rows[0].rfind("point,config_fingerprint,rmpflow.max_speed,scenario,method,seed,success,", 0), 0u) << rows[0];
  EXPECT_NE(rows[1].find(",0.2,location_pepper_bottle_center_lying,yang2021,1,"), std::string::npos) << rows[1];
  EXPECT_NE(rows[2].find(",0.29,location_pepper_bottle_center_lying,yang2021,1,"), std::string::npos) << rows[2];
  // The two points differ in their configuration, so their episodes differ.
  EXPECT_NE(rows[1].substr(rows[1].find(",yang2021,")), rows[2].substr(rows[2].find(",yang2021,")));
}

TEST_F(SweepCli, AMergeWithEpisodesMissingRunsNothingAndSaysSo) {
  const fs::path s = spec(kSpec), out = dir_ / "out";
  ASSERT_EQ(run("sweep --quiet --spec " + s.string() + " --out " + out.string() + " --shard 1/4").code, 0);
  const Result r = run("sweep --quiet --merge --spec " + s.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("missing: 1 of the sweep's 2 episodes"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
}

TEST_F(SweepCli, MalformedSpecsExit2NamingTheKey) {
  struct Case {
    std::string spec, says;
  };
  const std::string head = "scenarios: [location_banana_center_end]\nmethods: [mpc]\nseeds: 1\n";
  for (const Case& c : {Case{head + "grid: {mppi.particles: [200]}\nwobble: 1\n", "wobble: unknown key"},
                        Case{head + "grid: {}\n", "grid: empty"}, Case{head, "grid: missing"},
                        Case{head + "grid: {mppi.particles: []}\n", "grid.mppi.particles: expected a non-empty list"},
                        Case{head + "grid: {mppi.particle: [200]}\n", "grid.mppi.particle: no such key"},
                        Case{head + "grid: {mppi: [200]}\n", "grid.mppi: a section"},
                        Case{head + "grid: {mppi.particles: [0]}\n", "mppi.particles=0): mppi.particles: value 0 outside"},
                        Case{head + "grid: {mppi.particles: [fast]}\n", "mppi.particles"},
                        Case{head + "grid: {costs.straight_line.weight: [30, 30.0]}\n", "grid: grid points 0 and 1 are the same configuration"},
                        Case{"scenarios: [nope]\nmethods: [mpc]\nseeds: 1\ngrid: {mppi.particles: [200]}\n", "scenarios[0]: no scenario 'nope'"},
                        Case{"scenarios: [{suite: nope}]\nmethods: [mpc]\nseeds: 1\ngrid: {mppi.particles: [200]}\n", "scenarios[0].suite: unknown suite"},
                        Case{"scenarios: [location_banana_center_end]\nmethods: [mpcc]\nseeds: 1\ngrid: {mppi.particles: [200]}\n", "mpcc"},
                        Case{"scenarios: [location_banana_center_end]\nmethods: [mpc]\nseeds: [1, 1]\ngrid: {mppi.particles: [200]}\n", "seeds[1]: seed 1 named twice"},
                        Case{"scenarios: [location_banana_center_end]\nmethods: [mpc]\nseeds: 0\ngrid: {mppi.particles: [200]}\n", "seeds: expected a whole number"}}) {
    const fs::path s = spec(c.spec);
    const Result r = run("sweep --quiet --spec " + s.string() + " --out " + (dir_ / "never").string());
    EXPECT_EQ(r.code, 2) << c.spec << "\n" << r.out;
    EXPECT_NE(r.out.find(s.string()), std::string::npos) << c.spec << "\n" << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.spec << "\n" << r.out;
  }
  const fs::path s = spec(kSpec);
  for (const char* shard : {"0/2", "3/2", "2", "a/b", "1/2x", "-1/2"}) {
    const Result r = run("sweep --quiet --spec " + s.string() + " --out " + (dir_ / "never").string() + " --shard " + shard);
    EXPECT_EQ(r.code, 2) << shard << "\n" << r.out;
    EXPECT_NE(r.out.find("--shard"), std::string::npos) << shard << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(dir_ / "never")) << "nothing written for a bad spec";
}

// The specs shipped under scenes/sweeps/ load, with the grid their comments promise.
TEST(SweepSpec, ShippedSpecsLoad) {
  int specs = 0;
  for (const auto& e : fs::directory_iterator(std::string(HANDOVER_TEST_SCENES_DIR) + "/sweeps")) {
    if (e.is_directory()) continue;  // a spec's own scenarios (held_out/)
    const handover::SweepSpec spec = handover::loadSweepSpec(e.path().string());
    EXPECT_FALSE(spec.points.empty()) << e.path();
    EXPECT_FALSE(spec.scenario_files.empty()) << e.path();
    ++specs;
  }
  EXPECT_GE(specs, 1);
  const handover::SweepSpec s = handover::loadSweepSpec(std::string(HANDOVER_TEST_SCENES_DIR) + "/sweeps/straight_line_weight.yaml");
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.scenario_files.size(), 27u);  // the location suite
  EXPECT_EQ(s.points[0].config.pipeline.costs.straight_line.params.weight, 0);
  EXPECT_EQ(s.points[1].config.pipeline.costs.straight_line.params.weight, 30);
  EXPECT_EQ(s.points[0].config.perception, "oracle");
}

}  // namespace
