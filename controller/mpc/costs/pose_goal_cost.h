#pragma once
// Goal pose distance (paper Eq. pose), as the minimum over a goal set (Eq. cost-goal):
//   weight * min_g ( alpha_rot ||I - R_g^T R_t||_F + alpha_pos ||R_g^T (d_t - d_g)|| ).
// ||I - M||_F = sqrt(6 - 2 trace(M)) for a rotation M, and the rotation does not change the second norm.
#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"
#include "controller/mpc/costs/goal_distances.h"

namespace handover {

struct PoseGoalCostConfig {
  double weight = 1.0;
  double alpha_rot = 70.0;   // paper: alpha_1
  double alpha_pos = 220.0;  // paper: alpha_2
};
inline void fields(ConfigFields& f, PoseGoalCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
  f.field("alpha_rot", c.alpha_rot, 0, 1e6);
  f.field("alpha_pos", c.alpha_pos, 0, 1e6);
}

class PoseGoalCost final : public CostTermT<PoseGoalCost> {
 public:
  explicit PoseGoalCost(const PoseGoalCostConfig& c) : CostTermT("pose_goal"), c_(c) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>& g, V& cost) const {
    if (g.num_tcp_goals == 0) return;
    V best = V{} + S(1e30);
    for (int i = 0; i < g.num_tcp_goals; ++i) {
      const V rot = goalRotationDistance(k, g, i);
      const V pos = goalPositionDistance(k, g, i);
      best = simd::vmin(best, static_cast<S>(c_.alpha_rot) * rot + static_cast<S>(c_.alpha_pos) * pos);
    }
    cost = cost + best * static_cast<S>(c_.weight);
  }

 private:
  PoseGoalCostConfig c_;
};

}  // namespace handover
