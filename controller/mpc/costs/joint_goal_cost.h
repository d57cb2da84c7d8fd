#pragma once
// Joint-space L2 goal (Drop, going home): weight * sum_j (q_j - q_goal_j)^2.
#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"

namespace handover {

struct JointGoalCostConfig {
  double weight = 100.0;
};
inline void fields(ConfigFields& f, JointGoalCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
}

class JointGoalCost final : public CostTermT<JointGoalCost> {
 public:
  explicit JointGoalCost(const JointGoalCostConfig& c) : CostTermT("joint_goal"), c_(c) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>& g, V& cost) const {
    if (!g.has_q_goal) return;
    V sum = V{};
    for (int j = 0; j < kDof; ++j) {
      const V e = k.q[j] - g.q_goal[j];
      sum = sum + e * e;
    }
    cost = cost + sum * static_cast<S>(c_.weight);
  }

 private:
  JointGoalCostConfig c_;
};

}  // namespace handover
