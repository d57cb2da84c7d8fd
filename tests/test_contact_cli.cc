// `handover contact-eval`: a fresh held-out set from a seed through the shipped detector, written as
// predictions.csv (label,probability), trials.csv and metrics.json; a bad model file exits 2 naming it
// and writes nothing. `run --contact learned` closes the gripper on the learned detector.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using handover::testing::runCli;

TEST(ContactEvalCli, WritesPredictionsOfAFreshSetAndRefusesABadModel) {
  const fs::path dir = fs::temp_directory_path() / "handover_contact_cli";
  fs::remove_all(dir);
  auto r = runCli("contact-eval --seed 3 --samples 3000 --out " + (dir / "eval").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(dir / "eval" / "predictions.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "label,probability");
  int rows = 0, positives = 0;
  while (std::getline(in, line)) {
    ++rows;
    ASSERT_TRUE(line.rfind("0,", 0) == 0 || line.rfind("1,", 0) == 0) << line;
    positives += line[0] == '1';
    const double p = std::stod(line.substr(2));
    ASSERT_GE(p, 0.0);
    ASSERT_LE(p, 1.0);
  }
  EXPECT_EQ(rows, 3000);
  EXPECT_GT(positives, 30);
  const nlohmann::json m = nlohmann::json::parse(std::ifstream(dir / "eval" / "metrics.json"));
  EXPECT_GT(m["windows"]["auroc"].get<double>(), 0.9) << "the shipped detector ranks a fresh set's contacts";
  EXPECT_TRUE(fs::exists(dir / "eval" / "trials.csv"));

  std::ofstream(dir / "bad.tcn") << "handover-tcn 1\nkind contact\nwindow 5\n";
  r = runCli("contact-eval --seed 3 --samples 100 --model " + (dir / "bad.tcn").string() + " --out " + (dir / "never").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find((dir / "bad.tcn").string()), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "never"));
  r = runCli("contact-eval --seed 3 --samples 100 --method-arrival 1.5 --out " + (dir / "never").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--method-arrival"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "never"));
  fs::remove_all(dir);
}

TEST(ContactEvalCli, AnEpisodeClosesOnTheLearnedDetector) {
  const fs::path dir = fs::temp_directory_path() / "handover_contact_cli_run";
  fs::remove_all(dir);
  auto r = runCli("run --scenario " HANDOVER_TEST_SCENES_DIR "/scenarios/location_cracker_box_center_side.yaml --method yang2021 --perception oracle --contact learned --out " +
                  dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json e = nlohmann::json::parse(std::ifstream(dir / "episode.json"));
  EXPECT_TRUE(e["success"].get<bool>()) << e.dump(2).substr(0, 2000);
  r = runCli("run --scenario " HANDOVER_TEST_SCENES_DIR "/scenarios/location_cracker_box_center_side.yaml --method yang2021 --contact sometimes --out " + dir.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--contact"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

}  // namespace
