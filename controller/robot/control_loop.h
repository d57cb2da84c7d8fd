#pragma once
// Who calls the real-robot program's 1 kHz step: libfranka's control callback (franka_robot.h), or the
// mock backend's loop here, on the robot's own clock (as fast as it computes) or paced by the wall clock.
#include <chrono>
#include <functional>
#include <thread>

namespace handover {

class ControlLoop {
 public:
  virtual ~ControlLoop() = default;
  // Calls step() once per robot period until it returns false.
  virtual void run(const std::function<bool()>& step) = 0;
};

class MockControlLoop final : public ControlLoop {
 public:
  MockControlLoop(double period, bool wall_clock) : period_(period), wall_clock_(wall_clock) {}
  void run(const std::function<bool()>& step) override {
    auto next = std::chrono::steady_clock::now();
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_));
    while (step()) {
      if (!wall_clock_) continue;
      next += period;
      std::this_thread::sleep_until(next);
    }
  }

 private:
  double period_;
  bool wall_clock_;
};

}  // namespace handover
