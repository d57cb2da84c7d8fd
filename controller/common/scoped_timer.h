#pragma once
// Wall-clock milliseconds of a scope, appended to a sink when the scope ends (compute-time metrics).
#include <chrono>
#include <vector>

namespace handover {

class ScopedTimer {
 public:
  explicit ScopedTimer(std::vector<double>& sink) : sink_(sink), start_(Clock::now()) {}
  ~ScopedTimer() { sink_.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start_).count()); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  std::vector<double>& sink_;
  Clock::time_point start_;
};

}  // namespace handover
