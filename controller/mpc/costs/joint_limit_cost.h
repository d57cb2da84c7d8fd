#pragma once
// Joint position, velocity and acceleration bounds, as STORM keeps them: bands shrunk by `shrink` (a
// fraction of each range or limit), weight * sum of how far each value lies outside its band.
#include "controller/kinematics/joint_limits.h"
#include "controller/mpc/cost_term.h"

namespace handover {

struct JointLimitCostConfig {
  double weight = 5000.0;
  double shrink = 0.05;
};

class JointLimitCost final : public CostTermT<JointLimitCost> {
 public:
  JointLimitCost(const JointLimits& limits, const JointLimitCostConfig& c) : CostTermT("joint_limits"), c_(c) {
    for (int j = 0; j < kDof; ++j) {
      const double band = c.shrink * (limits.q_max[j] - limits.q_min[j]);
      lo_[j] = limits.q_min[j] + band;
      hi_[j] = limits.q_max[j] - band;
      dq_[j] = (1 - c.shrink) * limits.dq_max[j];
      ddq_[j] = (1 - c.shrink) * limits.ddq_max[j];
    }
  }

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>&, V& cost) const {
    using simd::vabs;
    using simd::vmax;
    V sum = V{};
    for (int j = 0; j < kDof; ++j) {
      sum = sum + vmax(k.q[j] - static_cast<S>(hi_[j]), V{}) + vmax(static_cast<S>(lo_[j]) - k.q[j], V{});
      sum = sum + vmax(vabs(k.dq[j]) - static_cast<S>(dq_[j]), V{}) + vmax(vabs(k.ddq[j]) - static_cast<S>(ddq_[j]), V{});
    }
    cost = cost + sum * static_cast<S>(c_.weight);
  }

 private:
  JointLimitCostConfig c_;
  double lo_[kDof], hi_[kDof], dq_[kDof], ddq_[kDof];
};

}  // namespace handover
