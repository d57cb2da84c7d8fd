// What a mesh object costs before its episode runs: the convex decomposition (once per mesh and process,
// cached) and the oracle's antipodal grasps on the triangles (once per episode), for the example ring,
// mug and tool (sim/mesh/example_meshes.h). In yardstick steps, measured beside the work.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "benchmarks/micro/local_yardstick.h"
#include "benchmarks/micro/yardstick.h"
#include "controller/common/scenes_dir.h"
#include "sim/mesh/convex_decomposition.h"
#include "sim/mesh/example_meshes.h"
#include "sim/oracle/antipodal_grasps.h"
#include "sim/scenario/example_objects.h"
#include "sim/scenario/scenario.h"

namespace handover {
namespace {

const char* kShapes[] = {"ring", "mug", "tool"};

TriangleMesh exampleMesh(int shape) { return shape == 0 ? torusMesh() : shape == 1 ? mugMesh() : toolMesh(); }

void BM_ConvexDecomposition(benchmark::State& state) {
  const TriangleMesh mesh = exampleMesh(static_cast<int>(state.range(0)));
  state.SetLabel(kShapes[state.range(0)]);
  LocalYardstick unit(1);
  size_t pieces = 0;
  for (auto _ : state) {
    pieces = convexDecomposition(mesh).size();
    unit.between(state);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
  unit.report(state);
}
BENCHMARK(BM_ConvexDecomposition)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MeshOracleGrasps(benchmark::State& state) {
  const std::string dir = (std::filesystem::temp_directory_path() / "handover_bench_mesh").string();
  std::filesystem::create_directories(dir);
  const ExampleObjectFiles files = writeExampleObject(kShapes[state.range(0)], "obj", dir);
  const Scenario scenario = loadScenario(files.scenario, scenesDir());
  state.SetLabel(kShapes[state.range(0)]);
  LocalYardstick unit(1);
  size_t grasps = 0;
  for (auto _ : state) {
    grasps = sampleAntipodalGrasps(scenario.object).size();
    unit.between(state);
  }
  state.counters["grasps"] = static_cast<double>(grasps);
  unit.report(state);
}
BENCHMARK(BM_MeshOracleGrasps)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace handover

int main(int argc, char** argv) { return handover::runBenchmarksWithRatios(argc, argv); }
