#pragma once
// A call's cost in robot-scene physics steps, timed alternately with the yardstick scene (the VM's speed
// drifts): the median over 20 rounds of `calls` calls and `steps` steps each.
#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

#include "benchmarks/harness/yardstick_scene.h"

namespace handover {

inline double physicsStepsPerCall(const std::function<void()>& call, int calls, int steps) {
  YardstickScene scene;
  std::vector<double> ratios;
  using Clock = std::chrono::steady_clock;
  for (int round = 0; round < 20; ++round) {
    const auto a = Clock::now();
    for (int i = 0; i < calls; ++i) call();
    const auto b = Clock::now();
    for (int i = 0; i < steps; ++i) scene.step();
    const auto c = Clock::now();
    ratios.push_back((std::chrono::duration<double>(b - a).count() / calls) / (std::chrono::duration<double>(c - b).count() / steps));
  }
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  return ratios[ratios.size() / 2];
}

}  // namespace handover
