#include "benchmarks/harness/motion_metrics.h"

namespace handover {

const char* motionPhaseName(MotionPhase phase) {
  switch (phase) {
    case MotionPhase::kApproach: return "approach";
    case MotionPhase::kGrasp: return "grasp";
    case MotionPhase::kDrop: return "drop";
  }
  return "unknown";
}

void MotionMetrics::add(const Eigen::Vector3d& p, MotionPhase phase) {
  if (samples_++ % decimation_ == 0) {
    p_.push_back(p);
    phase_.push_back(phase);
  }
}

Stats MotionMetrics::speed() const {
  std::vector<double> v;
  for (size_t i = 1; i + 1 < p_.size(); ++i) v.push_back((p_[i + 1] - p_[i - 1]).norm() / (2 * h_));
  return summarize(v);
}

Stats MotionMetrics::acceleration() const {
  std::vector<double> v;
  for (size_t i = 1; i + 1 < p_.size(); ++i) v.push_back((p_[i + 1] - 2 * p_[i] + p_[i - 1]).norm() / (h_ * h_));
  return summarize(v);
}

std::vector<double> MotionMetrics::jerks(const MotionPhase* only) const {
  std::vector<double> v;
  for (size_t i = 2; i + 2 < p_.size(); ++i)
    if (!only || phase_[i] == *only)
      v.push_back((p_[i + 2] - 2 * p_[i + 1] + 2 * p_[i - 1] - p_[i - 2]).norm() / (2 * h_ * h_ * h_));
  return v;
}

Stats MotionMetrics::jerk() const { return summarize(jerks(nullptr)); }
Stats MotionMetrics::jerk(MotionPhase phase) const { return summarize(jerks(&phase)); }

}  // namespace handover
