#include "controller/robot/acceleration_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover {

AccelerationIntegrator::AccelerationIntegrator(const JointLimits& limits, double period, double margin)
    : limits_(limits), dt_(period), margin_(margin) {
  if (!(period > 0) || !(margin > 0 && margin <= 1))
    throw std::invalid_argument("AccelerationIntegrator: period > 0 and margin in (0, 1] required");
}

void AccelerationIntegrator::reset(const Vec7& q, const Vec7& dq, const Vec7& ddq) {
  q_ = q;
  dq_ = dq;
  ddq_ = ddq;
}

const Vec7& AccelerationIntegrator::step(const Vec7& target) {
  for (int j = 0; j < kDof; ++j) {
    const double a_max = margin_ * limits_.ddq_max[j];
    const double da = margin_ * limits_.dddq_max[j] * dt_;
    // Accelerations reachable this period without breaking the jerk or acceleration limit.
    const double a_lo = std::max(ddq_[j] - da, -a_max), a_hi = std::min(ddq_[j] + da, a_max);
    // Speeds allowed: the velocity limit, and stopping before the position limit braking at a_max / 2.
    const double v_max = margin_ * limits_.dq_max[j];
    const double room_hi = std::max(limits_.q_max[j] - q_[j] - 1e-3, 0.0);
    const double room_lo = std::max(q_[j] - limits_.q_min[j] - 1e-3, 0.0);
    const double v_hi = std::min(v_max, std::sqrt(a_max * room_hi));
    const double v_lo = -std::min(v_max, std::sqrt(a_max * room_lo));
    double a = std::clamp(std::isfinite(target[j]) ? target[j] : 0.0, a_lo, a_hi);
    const double v = std::clamp(dq_[j] + a * dt_, std::min(v_lo, v_hi), std::max(v_lo, v_hi));
    a = std::clamp((v - dq_[j]) / dt_, a_lo, a_hi);
    ddq_[j] = a;
    dq_[j] += a * dt_;
    q_[j] += dq_[j] * dt_;
  }
  return dq_;
}

}  // namespace handover
