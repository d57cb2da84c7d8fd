#pragma once
// TCP speed, acceleration and jerk from the 1 kHz TCP trajectory. Filtering, stated: the positions are
// taken every 10 ms (100 Hz) and differentiated by central differences of that spacing,
//   v_i = (p_{i+1} - p_{i-1}) / 2h, a_i = (p_{i+1} - 2 p_i + p_{i-1}) / h^2,
//   j_i = (p_{i+2} - 2 p_{i+1} + 2 p_{i-1} - p_{i-2}) / 2h^3,   h = 10 ms,
// which removes the servo's millisecond ripple without smoothing the motion itself. Each sample carries
// the task's phase, so the jerk can also be read per phase (where the methods differ: the approach).
#include <vector>

#include "benchmarks/harness/stats.h"
#include "controller/common/types.h"

namespace handover {

// Approach: Wait and Approach once the robot has moved (the motion policy's own path); grasp: the straight
// lines in and out and the closing; drop: to the place pose, open, home.
enum class MotionPhase { kApproach, kGrasp, kDrop };
constexpr int kMotionPhases = 3;
const char* motionPhaseName(MotionPhase phase);

class MotionMetrics {
 public:
  explicit MotionMetrics(int decimation = 10, double period = 0.001) : decimation_(decimation), h_(decimation * period) {}
  // One 1 kHz sample; only samples while `recording` count (e.g. from the robot's first move).
  void add(const Eigen::Vector3d& p_tcp, MotionPhase phase = MotionPhase::kApproach);
  Stats speed() const;
  Stats acceleration() const;
  Stats jerk() const;
  // The jerk at the samples taken in `phase` (the stencil reaches two samples, 20 ms, across its edges).
  Stats jerk(MotionPhase phase) const;

 private:
  std::vector<double> jerks(const MotionPhase* only) const;

  int decimation_;
  double h_;
  long samples_ = 0;
  std::vector<Eigen::Vector3d> p_;
  std::vector<MotionPhase> phase_;
};

}  // namespace handover
