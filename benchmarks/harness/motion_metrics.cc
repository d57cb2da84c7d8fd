#include "benchmarks/harness/motion_metrics.h"

namespace handover {

void MotionMetrics::add(const Eigen::Vector3d& p) {
  if (samples_++ % decimation_ == 0) p_.push_back(p);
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

Stats MotionMetrics::jerk() const {
  std::vector<double> v;
  for (size_t i = 2; i + 2 < p_.size(); ++i)
    v.push_back((p_[i + 2] - 2 * p_[i + 1] + 2 * p_[i - 1] - p_[i - 2]).norm() / (2 * h_ * h_ * h_));
  return summarize(v);
}

}  // namespace handover
