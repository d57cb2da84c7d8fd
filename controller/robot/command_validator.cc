#include "controller/robot/command_validator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace handover {
namespace {

// Relative slack so that a command exactly at a limit is not refused for float rounding.
constexpr double kSlack = 1e-9;

bool within(double value, double limit) { return std::abs(value) <= limit * (1 + kSlack); }

std::string describe(const char* what, int joint, double value, double limit, const char* unit) {
  std::ostringstream ss;
  ss << "joint " << joint + 1 << " " << what << " " << value << " " << unit << " exceeds limit " << limit;
  return ss.str();
}

}  // namespace

CommandValidator::CommandValidator(const JointLimits& limits, double period) : limits_(limits), dt_(period) {
  if (!(period > 0)) throw std::invalid_argument("CommandValidator: period must be positive");
}

void CommandValidator::reset(const Vec7& q, const Vec7& dq) {
  q_d_ = q;
  dq_d_ = dq;
  ddq_d_.setZero();
}

bool CommandValidator::acceptVelocity(const Vec7& dq, std::string& reason) {
  if (!dq.allFinite()) {
    reason = "non-finite joint velocity command";
    return false;
  }
  return accept(q_d_ + dq * dt_, dq, reason);
}

bool CommandValidator::acceptPosition(const Vec7& q, std::string& reason) {
  if (!q.allFinite()) {
    reason = "non-finite joint position command";
    return false;
  }
  return accept(q, (q - q_d_) / dt_, reason);
}

bool CommandValidator::accept(const Vec7& q_next, const Vec7& dq_next, std::string& reason) {
  const Vec7 ddq = (dq_next - dq_d_) / dt_;
  const Vec7 dddq = (ddq - ddq_d_) / dt_;
  for (int i = 0; i < kDof; ++i) {
    if (q_next[i] < limits_.q_min[i] || q_next[i] > limits_.q_max[i]) {
      std::ostringstream ss;
      ss << "joint " << i + 1 << " position " << q_next[i] << " rad outside [" << limits_.q_min[i] << ", "
         << limits_.q_max[i] << "]";
      reason = ss.str();
      return false;
    }
    if (!within(dq_next[i], limits_.dq_max[i])) {
      reason = describe("velocity", i, dq_next[i], limits_.dq_max[i], "rad/s");
      return false;
    }
    if (!within(ddq[i], limits_.ddq_max[i])) {
      reason = describe("acceleration", i, ddq[i], limits_.ddq_max[i], "rad/s^2");
      return false;
    }
    if (!within(dddq[i], limits_.dddq_max[i])) {
      reason = describe("jerk", i, dddq[i], limits_.dddq_max[i], "rad/s^3");
      return false;
    }
  }
  q_d_ = q_next;
  dq_d_ = dq_next;
  ddq_d_ = ddq;
  return true;
}

}  // namespace handover
