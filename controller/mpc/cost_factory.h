#pragma once
// The explicit list of cost terms the MPC can use and their configuration: one block per term in the
// `costs:` section of a config file (its weight and parameters, `enabled: false` to drop it). The MPC
// core gets the built terms and knows none of them by name.
#include <memory>
#include <string>
#include <vector>

#include "controller/common/config_fields.h"
#include "controller/kinematics/joint_limits.h"
#include "controller/mpc/cost_term.h"
#include "controller/mpc/costs/goal_velocity_cost.h"
#include "controller/mpc/costs/joint_goal_cost.h"
#include "controller/mpc/costs/joint_limit_cost.h"
#include "controller/mpc/costs/manipulability_cost.h"
#include "controller/mpc/costs/pose_goal_cost.h"
#include "controller/mpc/costs/self_collision_cost.h"
#include "controller/mpc/costs/sphere_obstacle_cost.h"
#include "controller/mpc/costs/stop_cost.h"
#include "controller/mpc/costs/straight_line_cost.h"

namespace handover {

template <typename C>
struct CostTermConfig {
  bool enabled = true;
  C params;
};

struct OcclusionCostConfig {
  // The fingers between the camera and the hand hide it too: keep the TCP out (1 cm).
  ObstacleCostConfig obstacle{5000.0, 0.0, 0.01};
  double radius = OcclusionShape{}.radius;
};

struct CostsConfig {
  CostTermConfig<PoseGoalCostConfig> pose_goal;
  CostTermConfig<StraightLineCostConfig> straight_line;
  CostTermConfig<JointGoalCostConfig> joint_goal;
  CostTermConfig<GoalVelocityCostConfig> goal_velocity;
  CostTermConfig<ObstacleCostConfig> table_collision;
  // Keep a few centimetres from the human, not just out of contact.
  CostTermConfig<ObstacleCostConfig> hand_collision{true, {5000.0, 0.03, -1.0}};
  CostTermConfig<OcclusionCostConfig> occlusion;
  CostTermConfig<SelfCollisionCostConfig> self_collision;
  CostTermConfig<JointLimitCostConfig> joint_limits;
  CostTermConfig<ManipulabilityCostConfig> manipulability;
  CostTermConfig<StopCostConfig> stop;
};
void fields(ConfigFields& f, OcclusionCostConfig& c);
void fields(ConfigFields& f, CostsConfig& c);

// Names of every known term, in the order they are evaluated.
const std::vector<std::string>& costTermNames();

// Switches the term of that name on or off; throws std::invalid_argument for an unknown name.
void setTermEnabled(CostsConfig& costs, const std::string& name, bool enabled);

// The enabled terms, in costTermNames() order.
std::vector<std::unique_ptr<CostTerm>> makeCostTerms(const CostsConfig& costs, const RolloutKinematics& kin,
                                                     const JointLimits& limits);

}  // namespace handover
