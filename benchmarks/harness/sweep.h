#pragma once
// Running a parameter sweep (sweep_spec.h): every grid point x scenario x method x seed, one episode each,
// episodes in parallel. Each episode is written whole to
//   OUT/points/CONFIG_FINGERPRINT/episodes/SCENARIO/METHOD/seed_N.json
// (the folder of a grid point is named by its effective configuration, so specs that share a point share
// its episodes), and reused on a rerun (stored_result.h). OUT/sweep.csv: one row per episode of the
// sweep, a column per grid key, the outcome and the metrics, no wall-clock figures (the same episodes give
// the same file). A shard I/N runs the episodes k with k % N == I - 1 (k counting the sweep's rows) and
// writes OUT/sweep.shard-I-of-N.csv; shards may share OUT. A merge runs nothing: it needs every episode
// in OUT and writes OUT/sweep.csv, equal to the unsharded sweep's.
#include <string>

#include "benchmarks/harness/sweep_spec.h"

namespace handover {

struct SweepOptions {
  std::string out;
  int jobs = 1;
  int shard_index = 1, shard_count = 1;  // 1-based
  bool merge = false;
  bool dry_run = false;  // count what would run; run and write nothing
  bool progress = true;
};

struct SweepReport {
  int episodes = 0;  // of this shard
  int run = 0, reused = 0;
  std::string csv_path;  // empty for a dry run
};

// InputError for a folder holding another configuration's episodes, or (merge) a missing episode.
SweepReport runSweep(const SweepSpec& spec, const SweepOptions& options);

// InputError naming the spec if two scenarios share a name or two grid points a configuration (their
// episodes would be one file); runSweep checks it too.
void checkSweepDistinct(const SweepSpec& spec);

// "I/N" with 1 <= I <= N; UsageError-free: InputError naming --shard.
void parseShard(const std::string& text, int& index, int& count);

}  // namespace handover
