#pragma once
// Settling at the goal (STORM's hinged zero-velocity term): near the nearest TCP goal, joint speed costs
//   weight * sum_j dq_j^2 * max(0, 1 - distance / radius),
// so that the arm stops instead of drifting along its null space once the TCP is there.
#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"
#include "controller/geometry/primitive_distance.h"

namespace handover {

struct GoalVelocityCostConfig {
  double weight = 50.0;
  double radius = 0.15;  // m
};
inline void fields(ConfigFields& f, GoalVelocityCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
  f.field("radius", c.radius, 1e-3, 10);
}

class GoalVelocityCost final : public CostTermT<GoalVelocityCost> {
 public:
  explicit GoalVelocityCost(const GoalVelocityCostConfig& c) : CostTermT("goal_velocity"), c_(c) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>& g, V& cost) const {
    if (g.num_tcp_goals == 0 && !g.has_q_goal) return;
    V near = V{};
    if (g.num_tcp_goals > 0) {
      V best = V{} + S(1e30);
      for (int i = 0; i < g.num_tcp_goals; ++i)
        best = simd::vmin(best, geometry::norm3(k.tcp_p[0] - g.goal_p[i][0], k.tcp_p[1] - g.goal_p[i][1],
                                                k.tcp_p[2] - g.goal_p[i][2]));
      near = simd::vmax(S(1) - best * static_cast<S>(1.0 / c_.radius), V{});
    } else {
      near = V{} + S(1);
    }
    V sum = V{};
    for (int j = 0; j < kDof; ++j) sum = sum + k.dq[j] * k.dq[j];
    cost = cost + sum * near * static_cast<S>(c_.weight);
  }

 private:
  GoalVelocityCostConfig c_;
};

}  // namespace handover
