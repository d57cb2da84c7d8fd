#pragma once
// The project's speed yardstick, BM_RobotScenePhysicsStep: one physics step of the robot scene with the
// Panda holding home through SimRobot, with the solver options pinned (implicit, elliptic cones, Newton
// 100 iterations, noslip 4, MuJoCo's own collision filter) whatever the scene's are now. Machines differ several-fold; speeds are quoted as multiples of
// this step measured in the same run. Every micro-benchmark binary registers it and, through
// RatioReporter, prints each benchmark's time in these units after the table.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace handover {

void robotScenePhysicsStep(benchmark::State& state);

// Console output plus, at the end, every benchmark's real time over the yardstick's (per simulated
// second for a benchmark that sets the counter sim_s_per_iteration; over the counter yardstick_s, the
// unit measured beside the work, for a benchmark that sets it).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

 private:
  struct Time {
    std::string name;
    double seconds;          // real seconds per iteration (per simulated second)
    double local_yardstick;  // 0: none
  };
  std::vector<Time> times_;
};

// main() of a micro-benchmark binary: Google Benchmark's flags, the yardstick, the ratios.
int runBenchmarksWithRatios(int argc, char** argv);

}  // namespace handover
