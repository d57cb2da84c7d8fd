#pragma once
// Stop cost (STORM): the arm must be able to stop within the horizon,
//   weight * sum_j max(0, |dq_j| - deceleration * time_left)^2.
#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"

namespace handover {

struct StopCostConfig {
  double weight = 100.0;
  double deceleration = 1.5;  // rad/s^2
};
inline void fields(ConfigFields& f, StopCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
  f.field("deceleration", c.deceleration, 1e-3, 100);
}

class StopCost final : public CostTermT<StopCost> {
 public:
  explicit StopCost(const StopCostConfig& c) : CostTermT("stop"), c_(c) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>&, V& cost) const {
    const S v_max = static_cast<S>(c_.deceleration * k.time_left);
    V sum = V{};
    for (int j = 0; j < kDof; ++j) {
      const V e = simd::vmax(simd::vabs(k.dq[j]) - v_max, V{});
      sum = sum + e * e;
    }
    cost = cost + sum * static_cast<S>(c_.weight);
  }

 private:
  StopCostConfig c_;
};

}  // namespace handover
