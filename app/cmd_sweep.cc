#include <algorithm>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/sweep.h"
#include "controller/common/write_file.h"

namespace handover::cli {

namespace {
struct SweepCliOptions {
  std::string spec, out, shard, protocol;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool merge = false, dry_run = false, quiet = false;
};
}  // namespace

Command addSweep(CLI::App& app) {
  auto o = std::make_shared<SweepCliOptions>();
  CLI::App* c = app.add_subcommand(
      "sweep", "A parameter sweep: every grid point (run-configuration keys and values) x scenario x method x seed of "
               "the spec, one episode each, in parallel; resumable. Writes OUT/sweep.csv (a shard: "
               "OUT/sweep.shard-I-of-N.csv; --merge then writes sweep.csv from every shard's episodes).");
  c->add_option("--spec", o->spec, "sweep specification (YAML: scenarios, methods, seeds, grid; config, perception)")->required();
  c->add_option("--out", o->out, "results folder (shards may share it)")->required();
  c->add_option("--jobs", o->jobs, "episodes at once")->capture_default_str()->check(CLI::Range(1, 256));
  c->add_option("--shard", o->shard, "run only shard I of N (I/N, 1 <= I <= N): rows k with k % N == I - 1");
  c->add_flag("--merge", o->merge, "run nothing: write OUT/sweep.csv from the episodes the shards wrote (all must be there)");
  c->add_option("--protocol", o->protocol, "paper or handoversim for every grid point (or grid it: episode.protocol: [paper, handoversim]); default: the spec's configuration's")
      ->check(CLI::IsMember({"paper", "handoversim"}));
  c->add_flag("--dry-run", o->dry_run, "check the spec and count the episodes to run; run and write nothing");
  c->add_flag("--quiet", o->quiet, "no progress line");
  return [o] {
    SweepOptions s;
    if (!o->shard.empty()) parseShard(o->shard, s.shard_index, s.shard_count);
    if (o->merge && s.shard_count > 1) throw UsageError("--merge with --shard: a merge covers the whole sweep");
    SweepSpec spec = loadSweepSpec(o->spec);
    if (!o->protocol.empty()) {
      if (std::find(spec.grid_keys.begin(), spec.grid_keys.end(), "episode.protocol") != spec.grid_keys.end())
        throw UsageError("--protocol: the spec's grid varies episode.protocol");
      for (GridPoint& p : spec.points) p.config.protocol = o->protocol;
    }
    s.out = o->out;
    s.jobs = o->jobs;
    s.merge = o->merge;
    s.dry_run = o->dry_run;
    s.progress = !o->quiet;
    checkSweepDistinct(spec);
    if (!s.dry_run) checkWritableDir(s.out);
    const SweepReport r = runSweep(spec, s);
    if (s.dry_run) {
      std::cout << "sweep: " << spec.points.size() << " grid points, " << r.episodes << " episodes"
                << (s.shard_count > 1 ? " in shard " + o->shard : std::string()) << ": " << r.episodes - r.reused
                << " to run, " << r.reused << " done\n";
      return 0;
    }
    std::cout << "sweep: " << spec.points.size() << " grid points, " << r.episodes << " episodes"
              << (s.shard_count > 1 ? " in shard " + o->shard : std::string()) << " (" << r.run << " run, " << r.reused
              << " reused); " << r.csv_path << "\n";
    return 0;
  };
}

}  // namespace handover::cli
