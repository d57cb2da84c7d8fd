#pragma once
// Joint position, velocity and acceleration bounds, as STORM keeps them: bands shrunk by `shrink` (a
// fraction of each range or limit), weight * sum of how far each value lies outside its band.
#include <type_traits>

#include "controller/kinematics/joint_limits.h"
#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"

namespace handover {

struct JointLimitCostConfig {
  double weight = 5000.0;
  double shrink = 0.05;
};
inline void fields(ConfigFields& f, JointLimitCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
  f.field("shrink", c.shrink, 0, 0.5);
}

class JointLimitCost final : public CostTermT<JointLimitCost> {
 public:
  JointLimitCost(const JointLimits& limits, const JointLimitCostConfig& c) : CostTermT("joint_limits"), c_(c) {
    for (int j = 0; j < kDof; ++j) {
      const double band = c.shrink * (limits.q_max[j] - limits.q_min[j]);
      set(j, limits.q_min[j] + band, limits.q_max[j] - band, (1 - c.shrink) * limits.dq_max[j],
          (1 - c.shrink) * limits.ddq_max[j]);
    }
  }

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>&, V& cost) const {
    using simd::vabs;
    using simd::vmax;
    const Bands<S>& b = bands<S>();
    V sum = V{};
    for (int j = 0; j < kDof; ++j) {
      sum = sum + vmax(k.q[j] - b.hi[j], V{}) + vmax(b.lo[j] - k.q[j], V{});
      sum = sum + vmax(vabs(k.dq[j]) - b.dq[j], V{}) + vmax(vabs(k.ddq[j]) - b.ddq[j], V{});
    }
    cost = cost + sum * static_cast<S>(c_.weight);
  }

 private:
  template <typename S>
  struct Bands {
    S lo[kDof], hi[kDof], dq[kDof], ddq[kDof];
  };
  void set(int j, double lo, double hi, double dq, double ddq) {
    d_.lo[j] = lo, d_.hi[j] = hi, d_.dq[j] = dq, d_.ddq[j] = ddq;
    f_.lo[j] = static_cast<float>(lo), f_.hi[j] = static_cast<float>(hi), f_.dq[j] = static_cast<float>(dq),
    f_.ddq[j] = static_cast<float>(ddq);
  }
  template <typename S>
  const Bands<S>& bands() const {
    if constexpr (std::is_same_v<S, float>) return f_;
    else return d_;
  }

  JointLimitCostConfig c_;
  Bands<double> d_;
  Bands<float> f_;  // converted once, not per step
};

}  // namespace handover
