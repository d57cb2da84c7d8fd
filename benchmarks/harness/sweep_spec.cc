#include "benchmarks/harness/sweep_spec.h"

#include <algorithm>
#include <filesystem>

#include "benchmarks/harness/suite.h"
#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/pipeline/methods.h"

namespace handover {
namespace {

namespace fs = std::filesystem;

std::string yamlText(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

std::vector<std::string> scenarioFiles(const YamlReader& r, const std::string& path) {
  const YAML::Node list = r.raw("scenarios");
  if (!list) r.fail("scenarios", "missing (scenario names, files, or {suite: NAME})");
  if (!list.IsSequence() || list.size() == 0) r.fail("scenarios", "expected a non-empty list");
  const fs::path base = fs::path(path).parent_path();
  const std::string scenes = scenesDir();
  std::vector<std::string> files;
  auto add = [&files](const std::string& f) {
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  };
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string key = "scenarios[" + std::to_string(i) + "]";
    const YAML::Node item = list[i];
    if (item.IsMap()) {
      if (item.size() != 1 || !item["suite"] || !item["suite"].IsScalar())
        throw InputError(path, key, "expected a file name or {suite: NAME}");
      const std::string suite = item["suite"].Scalar();
      if (suite == "perception") throw InputError(path, key + ".suite", "the perception suite has no handovers to sweep");
      try {
        for (const std::string& f : suiteScenarios(suite, scenes)) add(f);
      } catch (const InputError& e) {
        throw InputError(path, key + ".suite", e.reason());
      }
      continue;
    }
    if (!item.IsScalar() || item.Scalar().empty()) throw InputError(path, key, "expected a file name or {suite: NAME}");
    const std::string name = item.Scalar();
    const fs::path beside = base / name, shipped = fs::path(scenes) / "scenarios" / (name + ".yaml");
    if (fs::is_regular_file(beside)) add(fs::weakly_canonical(beside).string());
    else if (name.find('/') == std::string::npos && fs::is_regular_file(shipped)) add(shipped.string());
    else throw InputError(path, key, "no scenario '" + name + "' (neither a file beside the spec nor a shipped scenario)");
  }
  return files;
}

std::vector<int> seeds(const YamlReader& r) {
  const YAML::Node n = r.raw("seeds");
  if (!n) r.fail("seeds", "missing (a list of seeds, or a count)");
  std::vector<int> out;
  auto seed = [&r](const YAML::Node& s, const std::string& what) {
    int v = 0;
    if (!s.IsScalar() || !YAML::convert<int>::decode(s, v) || v < 1 || v > 1000000) r.fail(what, "expected a whole number in [1, 1000000]");
    return v;
  };
  if (n.IsScalar()) {
    for (int i = 1, count = seed(n, "seeds"); i <= count; ++i) out.push_back(i);
  } else if (n.IsSequence() && n.size() > 0) {
    for (size_t i = 0; i < n.size(); ++i) {
      const int v = seed(n[i], "seeds[" + std::to_string(i) + "]");
      if (std::find(out.begin(), out.end(), v) != out.end()) r.fail("seeds[" + std::to_string(i) + "]", "seed " + std::to_string(v) + " named twice");
      out.push_back(v);
    }
  } else {
    r.fail("seeds", "expected a non-empty list of seeds, or a count");
  }
  return out;
}

// The node at a dotted path of the run configuration, or an undefined node if there is none. Walks with
// reset(): assigning a yaml-cpp Node to another would overwrite the tree, not move along it.
YAML::Node at(const YAML::Node& root, const std::string& dotted) {
  YAML::Node node;
  node.reset(root);
  size_t start = 0;
  for (;;) {
    const size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const YAML::Node& view = node;
    if (!view.IsMap() || part.empty() || !view[part]) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(view[part]);
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

}  // namespace

SweepSpec loadSweepSpec(const std::string& path) {
  const YamlReader r = YamlReader::fromFile(path);
  // Unknown keys first: a misspelt `seed:` is named as such, not reported as `seeds:` missing.
  for (const std::string& key : r.keys())
    if (key != "scenarios" && key != "methods" && key != "seeds" && key != "grid" && key != "config" && key != "perception")
      r.fail(key, "unknown key (a spec has scenarios, methods, seeds, grid, config, perception)");
  SweepSpec spec;
  spec.path = path;
  spec.scenario_files = scenarioFiles(r, path);
  const YAML::Node methods = r.raw("methods");
  if (!methods || !methods.IsSequence() || methods.size() == 0) r.fail("methods", "expected a non-empty list of methods");
  for (size_t i = 0; i < methods.size(); ++i) {
    const std::string key = "methods[" + std::to_string(i) + "]";
    if (!methods[i].IsScalar()) throw InputError(path, key, "expected a method name");
    const std::string name = methodByName(methods[i].Scalar(), path + ": " + key).name;
    if (std::find(spec.methods.begin(), spec.methods.end(), name) != spec.methods.end()) throw InputError(path, key, name + " named twice");
    spec.methods.push_back(name);
  }
  spec.seeds = seeds(r);

  EpisodeConfig base;
  std::string config_file;
  r.read("config", config_file);
  if (!config_file.empty()) base = loadEpisodeConfig((fs::path(path).parent_path() / config_file).string());
  std::string perception;
  r.read("perception", perception);
  if (!perception.empty()) {
    if (perception != "vision" && perception != "oracle") r.fail("perception", "expected vision or oracle, found '" + perception + "'");
    base.perception = perception;
  }

  if (!r.has("grid")) r.fail("grid", "missing (dotted run-configuration keys, each with a list of values)");
  const YamlReader grid = r.child("grid");
  const YAML::Node grid_node = r.raw("grid");
  if (!grid_node.IsMap() || grid_node.size() == 0) r.fail("grid", "empty: name at least one key with its values");
  const YAML::Node base_yaml = configToYaml(base);
  std::vector<std::vector<YAML::Node>> values;
  for (const std::string& key : grid.keys()) {
    const std::string where = "grid." + key;
    if (!at(base_yaml, key)) throw InputError(path, where, "no such key in the run configuration (`handover config` lists them)");
    const YAML::Node v = grid.raw(key);
    if (!v.IsSequence() || v.size() == 0) throw InputError(path, where, "expected a non-empty list of values");
    if (at(base_yaml, key).IsMap()) throw InputError(path, where, "a section, not a key: name one of its keys");
    spec.grid_keys.push_back(key);
    values.emplace_back(v.begin(), v.end());
  }
  r.finish();

  // Every combination, odometer order: the last key fastest.
  std::vector<size_t> index(values.size(), 0);
  for (;;) {
    YAML::Node yaml = YAML::Clone(base_yaml);
    GridPoint point;
    std::string label;
    for (size_t k = 0; k < values.size(); ++k) {
      at(yaml, spec.grid_keys[k]) = values[k][index[k]];
      point.values.push_back(yamlText(values[k][index[k]]));
      label += (k ? ", " : "") + spec.grid_keys[k] + "=" + point.values.back();
    }
    // Loaded as any configuration file is, so types and ranges are checked; errors name the grid point.
    YAML::Emitter text;
    text << yaml;
    loadConfig(YamlReader::fromString(text.c_str(), path + " (grid point " + label + ")"), point.config);
    spec.points.push_back(std::move(point));
    size_t k = values.size();
    while (k > 0 && ++index[k - 1] == values[k - 1].size()) index[--k] = 0;
    if (k == 0) break;
  }
  return spec;
}

}  // namespace handover
