#pragma once
#include <benchmark/benchmark.h>

#include <chrono>

#include "benchmarks/harness/yardstick_scene.h"

namespace handover {

// The unit measured beside the work, 400 yardstick steps (about 10 ms) after every 32 iterations, timing
// paused: this VM's speed drifts by tens of percent within minutes, and the yardstick measured once in a
// run moved the ratio with it (11.6 and 23.4 for the same iteration a minute apart).
// Set as the counter yardstick_s, which RatioReporter divides by.
class LocalYardstick {
 public:
  explicit LocalYardstick(int every = 32) : every_(every) {}
  void between(benchmark::State& state) {
    if (++iterations_ % every_ != 0) return;
    state.PauseTiming();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 400; ++i) scene_.step();
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    steps_ += 400;
    state.ResumeTiming();
  }
  // Seconds per yardstick step so far (0 before the first measurement).
  double seconds() const { return steps_ > 0 ? seconds_ / static_cast<double>(steps_) : 0.0; }
  void report(benchmark::State& state) const {
    if (steps_ > 0) state.counters["yardstick_s"] = seconds_ / static_cast<double>(steps_);
  }

 private:
  int every_;
  YardstickScene scene_;
  long iterations_ = 0, steps_ = 0;
  double seconds_ = 0;
};

}  // namespace handover
