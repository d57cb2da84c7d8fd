#include "benchmarks/micro/yardstick.h"

#include <cstdio>

#include "benchmarks/harness/yardstick_scene.h"

namespace handover {

void robotScenePhysicsStep(benchmark::State& state) {
  YardstickScene scene;
  for (auto _ : state) scene.step();
  // Real-time factor: simulated seconds per wall second = steps/s * timestep.
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * scene.timestep(), benchmark::Counter::kIsRate);
}

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& r : runs) {
    if (r.run_type != Run::RT_Iteration || r.iterations <= 0) continue;
    double t = r.real_accumulated_time / static_cast<double>(r.iterations);
    const auto per_sim = r.counters.find("sim_s_per_iteration");  // a benchmark of whole episodes
    if (per_sim != r.counters.end() && per_sim->second.value > 0) t /= per_sim->second.value;
    const auto local = r.counters.find("yardstick_s");  // the unit measured beside the work
    times_.push_back({r.benchmark_name(), t, local != r.counters.end() ? local->second.value : 0.0});
  }
}

void RatioReporter::Finalize() {
  ConsoleReporter::Finalize();
  double yardstick = 0;
  for (const Time& t : times_)
    if (t.name.rfind("BM_RobotScenePhysicsStep", 0) == 0) yardstick = t.seconds;
  if (yardstick <= 0) return;
  std::printf("\nIn robot-scene physics steps (BM_RobotScenePhysicsStep = %.1f us in this run):\n", yardstick * 1e6);
  for (const Time& t : times_) {
    if (t.local_yardstick > 0)
      std::printf("  %-60s %10.2f  (unit measured beside it: %.1f us)\n", t.name.c_str(), t.seconds / t.local_yardstick,
                  t.local_yardstick * 1e6);
    else
      std::printf("  %-60s %10.2f\n", t.name.c_str(), t.seconds / yardstick);
  }
}

int runBenchmarksWithRatios(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_RobotScenePhysicsStep", robotScenePhysicsStep)->MinTime(1.0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace handover
