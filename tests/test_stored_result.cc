// Resume reads back only what this run would have written: complete files about what their path says,
// from the same configuration and scenario files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "benchmarks/harness/episode_config.h"
#include "benchmarks/harness/episode_json.h"
#include "benchmarks/harness/stored_result.h"

namespace handover {
namespace {

namespace fs = std::filesystem;
using Verdict = StoredResult::Verdict;

class StoredEpisode : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() / ("handover_stored_" + std::to_string(::getpid()) + ".json");
    EpisodeResult r;
    r.scenario = "location_banana_center_end";
    r.method = "mpc";
    r.motion = "mpc";
    r.seed = 2;
    r.success = true;
    r.approach_time_s = 3.1;
    r.total_time_s = 5.2;
    r.config_fingerprint = configFingerprint(EpisodeConfig{});
    r.scenario_fingerprint = "00000000000000aa";
    r.version = "test";
    episode_ = toJson(r);
    expected_ = {{{"/scenario", "location_banana_center_end"}, {"/method", "mpc"}, {"/motion", "mpc"}, {"/seed", 2}},
                 r.config_fingerprint, r.scenario_fingerprint};
  }
  void TearDown() override { fs::remove(path_); }
  StoredResult readBack(const std::string& text) {
    std::ofstream(path_.string()) << text;
    return readStoredResult(path_, episodeRequiredKeys(), expected_);
  }
  fs::path path_;
  nlohmann::json episode_;
  ResultIdentity expected_;
};

TEST_F(StoredEpisode, AWholeEpisodeOfThisRunIsReused) {
  const StoredResult s = readBack(episode_.dump(2));
  EXPECT_EQ(s.verdict, Verdict::reuse) << s.reason;
  EXPECT_EQ(s.json["seed"], 2);
}

TEST_F(StoredEpisode, TruncatedEmptyOrIncompleteFilesAreRedone) {
  const std::string text = episode_.dump(2);
  EXPECT_EQ(readBack(text.substr(0, text.size() / 2)).verdict, Verdict::redo);
  EXPECT_EQ(readBack("").verdict, Verdict::redo);
  StoredResult s = readBack("{}");
  EXPECT_EQ(s.verdict, Verdict::redo);
  EXPECT_EQ(s.reason, "incomplete: /scenario: missing");
  s = readBack("{\"success\": true}");
  EXPECT_EQ(s.verdict, Verdict::redo);
  EXPECT_EQ(readBack("[1, 2]").reason, "incomplete: not a JSON object");
  nlohmann::json j = episode_;
  j["tcp_jerk"].erase("median");
  s = readBack(j.dump());
  EXPECT_EQ(s.verdict, Verdict::redo);
  EXPECT_EQ(s.reason, "incomplete: /tcp_jerk/median: missing");
}

TEST_F(StoredEpisode, AWrongTypeIsRedoneLikeATruncatedFile) {
  nlohmann::json j = episode_;
  j["success"] = "yes";
  StoredResult s = readBack(j.dump());
  EXPECT_EQ(s.verdict, Verdict::redo);
  EXPECT_EQ(s.reason, "incomplete: /success: expected true or false, found \"yes\"");
  j = episode_;
  j["seed"] = 2.5;
  EXPECT_EQ(readBack(j.dump()).verdict, Verdict::redo);
}

TEST_F(StoredEpisode, AFileAboutAnotherScenarioMethodOrSeedThanItsPathIsRedone) {
  for (const auto& [key, value] : {std::pair<std::string, nlohmann::json>{"scenario", "location_banana_left_end"},
                                   {"method", "yang2021"}, {"seed", 3}}) {
    nlohmann::json j = episode_;
    j[key] = value;
    const StoredResult s = readBack(j.dump());
    EXPECT_EQ(s.verdict, Verdict::redo) << key;
    EXPECT_NE(s.reason.find("its path says"), std::string::npos) << s.reason;
  }
}

// yang2021 was once the task-space attractor and is RMPflow now: an episode of the same name but another
// motion is not this run's, and one written before the motion was recorded cannot tell.
TEST_F(StoredEpisode, AnEpisodeOfAnotherMotionUnderTheSameMethodNameIsRedone) {
  nlohmann::json j = episode_;
  j["motion"] = "attractor";
  StoredResult s = readBack(j.dump());
  EXPECT_EQ(s.verdict, Verdict::redo);
  EXPECT_EQ(s.reason, "/motion is \"attractor\", its path says \"mpc\"");
  j.erase("motion");
  s = readBack(j.dump());
  EXPECT_EQ(s.verdict, Verdict::redo);
  EXPECT_EQ(s.reason, "incomplete: /motion: missing");
}

TEST_F(StoredEpisode, AnotherConfigurationIsRefusedAndChangedScenarioFilesRedone) {
  EpisodeConfig other;
  other.time_limit_s = 13;
  nlohmann::json j = episode_;
  j["config_fingerprint"] = configFingerprint(other);
  EXPECT_NE(j["config_fingerprint"], episode_["config_fingerprint"]);
  EXPECT_EQ(readBack(j.dump()).verdict, Verdict::other_configuration);
  j = episode_;
  j.erase("config_fingerprint");  // written before fingerprints were recorded: cannot tell, so redone
  EXPECT_EQ(readBack(j.dump()).verdict, Verdict::redo);
  j = episode_;
  j["scenario_fingerprint"] = "00000000000000bb";
  const StoredResult s = readBack(j.dump());
  EXPECT_EQ(s.verdict, Verdict::redo);
  EXPECT_NE(s.reason.find("scenario's files have changed"), std::string::npos) << s.reason;
}

TEST(ConfigFingerprint, SameValuesSameFingerprintWhateverTheFileSays) {
  EpisodeConfig a, b;
  EXPECT_EQ(configFingerprint(a), configFingerprint(b));
  b.pipeline.mppi.particles += 1;
  EXPECT_NE(configFingerprint(a), configFingerprint(b));
  b = EpisodeConfig{};
  loadConfig(YamlReader::fromString("episode: {time_limit_s: 25.0}\n", "defaults-as-text"), b);  // a default, written out
  EXPECT_EQ(configFingerprint(a), configFingerprint(b));
}

}  // namespace
}  // namespace handover
