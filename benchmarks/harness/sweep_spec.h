#pragma once
// A parameter sweep's specification (YAML), read strictly:
//   scenarios: [location_banana_center_end, my/own.yaml, {suite: rotation}]  # names, files, whole suites
//   methods: [mpc, yang2021]
//   seeds: [1, 2, 3]            # or a count: 3 means 1, 2, 3
//   grid:                       # run-configuration keys, dotted, each with its values
//     mppi.particles: [200, 500]
//     costs.straight_line.weight: [0, 30]
//   config: base.yaml           # optional: the run configuration the grid changes (default: the defaults)
//   perception: oracle          # optional: vision | oracle, over the configuration's
// Files are relative to the spec's folder; a bare name is scenes/scenarios/NAME.yaml. Every grid point's
// configuration is built and checked on loading: an unknown key, a value of the wrong type or out of
// range, an empty grid or an empty list of values is an InputError naming the spec and the key.
#include <string>
#include <vector>

#include "benchmarks/harness/episode_config.h"

namespace handover {

struct GridPoint {
  std::vector<std::string> values;  // one per grid key, as YAML text
  EpisodeConfig config;
};

struct SweepSpec {
  std::string path;
  std::vector<std::string> scenario_files;  // in spec order, each once
  std::vector<std::string> methods;
  std::vector<int> seeds;
  std::vector<std::string> grid_keys;  // in spec order
  std::vector<GridPoint> points;       // every combination, the last key varying fastest
};

SweepSpec loadSweepSpec(const std::string& path);

}  // namespace handover
