#pragma once
// Settling at the goal (STORM's hinged zero-velocity term): near a TCP goal, joint speed costs
//   weight * sum_j dq_j^2 * max_g [ max(0, 1 - distance_g / radius) * max(0, 1 - rotation_g / rotation_radius) ],
// so that the arm stops instead of drifting along its null space once the TCP is there. "There" is the
// goal's pose, not only its position: hinged on the distance alone, the term held a TCP 2-4 cm from its
// standoff with 60-75 degrees still to turn (turning the wrist cost more speed than the pose gained within
// the horizon; rotation_banana, mpc, seed 1). rotation: ||I - R_g^T R||_F as the pose cost's.
#include <cmath>

#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"
#include "controller/mpc/costs/goal_distances.h"

namespace handover {

struct GoalVelocityCostConfig {
  double weight = 50.0;
  double radius = 0.15;  // m
  double angle_radius_deg = 20;  // the hinge's width in orientation (the task's standoff tolerance); 180: position alone
};
inline void fields(ConfigFields& f, GoalVelocityCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
  f.field("radius", c.radius, 1e-3, 10);
  f.field("angle_radius_deg", c.angle_radius_deg, 1, 180);
}

class GoalVelocityCost final : public CostTermT<GoalVelocityCost> {
 public:
  explicit GoalVelocityCost(const GoalVelocityCostConfig& c)
      : CostTermT("goal_velocity"),
        c_(c),
        by_position_(c.angle_radius_deg >= 180),
        rotation_radius_(2 * std::sqrt(2.0) * std::sin(c.angle_radius_deg * M_PI / 360)) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>& g, V& cost) const {
    if (g.num_tcp_goals == 0 && !g.has_q_goal) return;
    V near = V{};
    if (g.num_tcp_goals > 0) {
      for (int i = 0; i < g.num_tcp_goals; ++i) {
        V near_i = simd::vmax(S(1) - goalPositionDistance(k, g, i) * static_cast<S>(1.0 / c_.radius), V{});
        if (!by_position_)
          near_i = near_i * simd::vmax(S(1) - goalRotationDistance(k, g, i) * static_cast<S>(1.0 / rotation_radius_), V{});
        near = simd::vmax(near, near_i);
      }
    } else {
      near = V{} + S(1);
    }
    V sum = V{};
    for (int j = 0; j < kDof; ++j) sum = sum + k.dq[j] * k.dq[j];
    cost = cost + sum * near * static_cast<S>(c_.weight);
  }

 private:
  GoalVelocityCostConfig c_;
  bool by_position_;        // 180 degrees: the distance alone, as STORM's
  double rotation_radius_;  // ||I - R||_F at angle_radius_deg
};

}  // namespace handover
