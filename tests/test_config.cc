// Configuration: every struct's keys listed once (config_fields.h), the shipped defaults file holding
// every key at the code's default, errors naming the file and the key path at load time.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "benchmarks/harness/episode_config.h"
#include "controller/common/input_error.h"
#include "controller/mpc/cost_factory.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

// Every key path of a YAML map ("costs.stop.weight"), leaves only.
void keyPaths(const YAML::Node& node, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : node) {
    const std::string path = prefix.empty() ? kv.first.as<std::string>() : prefix + "." + kv.first.as<std::string>();
    if (kv.second.IsMap()) keyPaths(kv.second, path, out);
    else out.insert(path);
  }
}

std::string errorOf(const std::string& yaml) {
  try {
    EpisodeConfig c;
    loadConfig(YamlReader::fromString(yaml, "run.yaml"), c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ShippedDefaultsFileHoldsEveryKeyAtTheCodesDefault) {
  const std::string path = kScenes + "/config/defaults.yaml";
  const EpisodeConfig loaded = loadEpisodeConfig(path);
  // Same values: both written out by the one field list.
  EXPECT_EQ(configToYamlText(loaded), configToYamlText(EpisodeConfig{}));
  // Same keys: none missing from the file (an unknown one would not have loaded).
  std::set<std::string> in_file, in_code;
  keyPaths(YAML::LoadFile(path), "", in_file);
  keyPaths(configToYaml(EpisodeConfig{}), "", in_code);
  EXPECT_EQ(in_file, in_code);
  EXPECT_GT(in_code.size(), 120u);  // every section's keys, not a few of them
  for (const std::string& term : costTermNames()) EXPECT_EQ(in_file.count("costs." + term + ".weight"), 1u) << term;
}

TEST(Config, WrittenConfigReadsBackToTheSameValues) {
  EpisodeConfig c;
  c.time_limit_s = 13;
  c.pipeline.mppi.particles = 200;
  c.pipeline.mppi.seed = 123456789;
  c.pipeline.costs.straight_line.params.weight = 0.1 + 0.2;  // a value with no short decimal form
  c.pipeline.costs.stop.enabled = false;
  c.pipeline.task.place_position = Eigen::Vector3d(0.31, -0.44, 0.29);
  c.oracle.sampling.depths = {0.015};
  const std::string text = configToYamlText(c);
  EpisodeConfig back;
  loadConfig(YamlReader::fromString(text, "written.yaml"), back);
  EXPECT_EQ(configToYamlText(back), text);
  EXPECT_EQ(back.pipeline.costs.straight_line.params.weight, 0.1 + 0.2);
  EXPECT_FALSE(back.pipeline.costs.stop.enabled);
  EXPECT_EQ(back.pipeline.mppi.seed, 123456789u);
}

TEST(Config, EveryErrorNamesTheFileTheKeyPathAndTheReason) {
  struct Case {
    const char* yaml;
    const char* says;
  };
  for (const Case& c : {Case{"costs: {pose_goal: {wieght: 1}}", "run.yaml: costs.pose_goal.wieght: unknown key"},
                        Case{"costs: {no_such_cost: {weight: 1}}", "run.yaml: costs.no_such_cost: unknown key"},
                        Case{"costs: {stop: {weight: -3}}", "run.yaml: costs.stop.weight: value -3 outside"},
                        Case{"costs: {occlusion: {radius: abc}}", "costs.occlusion.radius: expected a finite number, found 'abc'"},
                        Case{"costs: {occlusion: {radius: [1]}}", "costs.occlusion.radius: expected a finite number, found a list"},
                        Case{"costs: {occlusion: {radius: {r: 1}}}", "costs.occlusion.radius: expected a finite number, found a map"},
                        Case{"costs: {occlusion: {radius: }}", "costs.occlusion.radius: expected a finite number, found nothing"},
                        Case{"costs: {occlusion: {[radius]: 1}}", "run.yaml: costs.occlusion (line 1): a key must be a name, found a list"},
                        Case{"costs: 3", "run.yaml: costs: expected a map of keys, found '3'"},
                        Case{"costs: {hand_collision: {enabled: maybe}}", "costs.hand_collision.enabled: expected true or false"},
                        Case{"mppi: {particles: 2.5}", "mppi.particles: expected an integer"},
                        Case{"mppi: {seed: -1}", "mppi.seed: expected a non-negative integer"},
                        Case{"mppi: {particles: 4}", "mppi.zero_sequences: needs particles >= zero_sequences + 2"},
                        Case{"mppi: {dt: [0.02]}", "mppi.dt: expected a list of at least 2 numbers, found 1"},
                        Case{"mppi: {dt: 0.02}", "mppi.dt: expected a list of at least 2 numbers, found '0.02'"},
                        Case{"task: {workspace_min: [1, 1, 1], workspace_max: [0, 0, 0]}", "task.workspace_min: must be below"},
                        Case{"task: {place_position: [0.3, 0.1]}", "task.place_position: expected 3 numbers"},
                        Case{"episode: {body_tracking: {rate_hz: 0}}", "episode.body_tracking.rate_hz: value 0 outside"},
                        Case{"oracle: {sampling: {depths: [0.5]}}", "oracle.sampling.depths: item 0 must be a number in [0, 0.05], found '0.5'"},
                        Case{"obstacles: {hand_sphere_radius: 1}", "obstacles.hand_sphere_radius: value 1 outside"},
                        Case{"proposal: {speed: fast}", "proposal.speed: expected a finite number"},
                        Case{"contact: {consecutive: 0}", "contact.consecutive: value 0 outside"},
                        Case{"selection: {w_prev: -1}", "selection.w_prev: value -1 outside"},
                        Case{"reactive: {max_speed: 9}", "reactive.max_speed: value 9 outside"},
                        Case{"mpc: {}", "run.yaml: mpc: unknown key"},
                        Case{"costs: [1, 2]", "run.yaml: costs: expected a map of keys"},
                        Case{"mppi: {particles: 64}\nmppi: {particles: 128}", "run.yaml: mppi (line 2): duplicated key"},
                        Case{"mppi:\n  particles: 64\n  particles: 128\n", "run.yaml: mppi.particles (line 3): duplicated key"},
                        Case{"costs: {stop: {weight: 1, weight: 2}}", "costs.stop.weight (line 1): duplicated key"}}) {
    const std::string error = errorOf(c.yaml);
    SCOPED_TRACE(c.yaml);
    EXPECT_NE(error.find(c.says), std::string::npos) << c.yaml << "\n  said: " << error;
  }
  EXPECT_EQ(errorOf("costs: {stop: {weight: 3}}\nmppi: {particles: 64}"), "");
}

TEST(Config, NestingIsCappedBeforeTheParserRecurses) {
  const std::string deep_flow = "costs: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_EQ(errorOf(deep_flow), "run.yaml: line 1: nested deeper than 64 levels");
  std::string deep_block = "a:\n";
  for (int i = 1; i < 900; ++i) deep_block += std::string(i, ' ') + "a:\n";
  EXPECT_NE(errorOf(deep_block).find("nested deeper than 64 levels"), std::string::npos) << errorOf(deep_block);
  // Brackets inside quoted text are text.
  EXPECT_EQ(errorOf("task: {place_position: [0.3, 0.1, 0.4]}  # \"[[[[\"\n"), "");
}

TEST(Config, DirectoriesMissingAndOversizedFilesAreRefusedByName) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handover_config_dir";
  std::filesystem::create_directories(dir);
  const auto errorOfFile = [](const std::string& path) {
    try {
      loadEpisodeConfig(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(errorOfFile(dir.string()), dir.string() + ": is a directory, not a YAML file");
  EXPECT_EQ(errorOfFile((dir / "none.yaml").string()), (dir / "none.yaml").string() + ": cannot open file: no such file");
  const std::filesystem::path big = dir / "big.yaml";
  std::ofstream(big) << "# " << std::string(YamlReader::kMaxBytes, 'x') << "\n";
  EXPECT_NE(errorOfFile(big.string()).find(big.string() + ": file of "), std::string::npos);
  EXPECT_NE(errorOfFile(big.string()).find("larger than the 1024 KiB"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Config, ATypoFailsWhenTheFileIsReadWhateverTheMethod) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "handover_typo_config.yaml";
  std::ofstream(path) << "reactive: {max_speed: 0.2}\ncosts:\n  straight_line: {weigth: 3}\n";
  try {
    loadEpisodeConfig(path.string());
    FAIL() << "accepted a typo";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_EQ(e.key(), "costs.straight_line.weigth");
  }
  std::filesystem::remove(path);
}

TEST(Config, DisabledTermsAreNotBuiltAndTheOthersKeepTheirOrder) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(kScenes));
  const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain);
  const RolloutKinematics kin(chain, collision);
  CostsConfig costs;
  loadConfig(YamlReader::fromString("{stop: {enabled: false}, occlusion: {enabled: false, radius: 0.2}}", "c"), costs);
  std::vector<std::string> built, expected;
  for (const auto& term : makeCostTerms(costs, kin, chain.limits())) built.push_back(term->name());
  for (const std::string& name : costTermNames())
    if (name != "stop" && name != "occlusion") expected.push_back(name);
  EXPECT_EQ(built, expected);
  EXPECT_EQ(makeCostTerms(CostsConfig{}, kin, chain.limits()).size(), costTermNames().size());
}

}  // namespace
}  // namespace handover
