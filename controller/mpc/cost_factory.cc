#include "controller/mpc/cost_factory.h"

#include <functional>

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
namespace {

using Maker = std::function<std::unique_ptr<CostTerm>(const YamlReader&, const RolloutKinematics&, const JointLimits&)>;

ObstacleCostConfig obstacleConfig(const YamlReader& r, double default_margin = 0.0, double default_tcp_radius = -1.0) {
  ObstacleCostConfig c;
  c.margin = default_margin;
  c.tcp_radius = default_tcp_radius;
  r.read("weight", c.weight, 0, 1e9);
  r.read("margin", c.margin, 0, 1);
  r.read("tcp_radius", c.tcp_radius, -1, 1);
  return c;
}

const std::vector<std::pair<std::string, Maker>>& registry() {
  static const std::vector<std::pair<std::string, Maker>> list = {
      {"pose_goal", [](const YamlReader& r, const RolloutKinematics&, const JointLimits&) {
         PoseGoalCostConfig c;
         r.read("weight", c.weight, 0, 1e9);
         r.read("alpha_rot", c.alpha_rot, 0, 1e6);
         r.read("alpha_pos", c.alpha_pos, 0, 1e6);
         return std::make_unique<PoseGoalCost>(c);
       }},
      {"straight_line", [](const YamlReader& r, const RolloutKinematics&, const JointLimits&) {
         StraightLineCostConfig c;
         r.read("weight", c.weight, 0, 1e9);
         r.read("min_speed", c.min_speed, 0, 10);
         r.read("fade_distance", c.fade_distance, 1e-3, 10);
         return std::make_unique<StraightLineCost>(c);
       }},
      {"joint_goal", [](const YamlReader& r, const RolloutKinematics&, const JointLimits&) {
         JointGoalCostConfig c;
         r.read("weight", c.weight, 0, 1e9);
         return std::make_unique<JointGoalCost>(c);
       }},
      {"goal_velocity", [](const YamlReader& r, const RolloutKinematics&, const JointLimits&) {
         GoalVelocityCostConfig c;
         r.read("weight", c.weight, 0, 1e9);
         r.read("radius", c.radius, 1e-3, 10);
         return std::make_unique<GoalVelocityCost>(c);
       }},
      {"table_collision", [](const YamlReader& r, const RolloutKinematics& kin, const JointLimits&) {
         return std::make_unique<SphereObstacleCost<TableShape>>("table_collision", kin, obstacleConfig(r));
       }},
      {"hand_collision", [](const YamlReader& r, const RolloutKinematics& kin, const JointLimits&) {
         // Keep a few centimetres from the human, not just out of contact.
         return std::make_unique<SphereObstacleCost<HandShape>>("hand_collision", kin, obstacleConfig(r, 0.03));
       }},
      {"occlusion", [](const YamlReader& r, const RolloutKinematics& kin, const JointLimits&) {
         OcclusionShape shape;
         r.read("radius", shape.radius, 0, 1);
         // The fingers between the camera and the hand hide it too: keep the TCP out (1 cm).
         return std::make_unique<SphereObstacleCost<OcclusionShape>>("occlusion", kin, obstacleConfig(r, 0.0, 0.01), shape);
       }},
      {"self_collision", [](const YamlReader& r, const RolloutKinematics& kin, const JointLimits&) {
         SelfCollisionCostConfig c;
         r.read("weight", c.weight, 0, 1e9);
         return std::make_unique<SelfCollisionCost>(kin, c);
       }},
      {"joint_limits", [](const YamlReader& r, const RolloutKinematics&, const JointLimits& limits) {
         JointLimitCostConfig c;
         r.read("weight", c.weight, 0, 1e9);
         r.read("shrink", c.shrink, 0, 0.5);
         return std::make_unique<JointLimitCost>(limits, c);
       }},
      {"manipulability", [](const YamlReader& r, const RolloutKinematics&, const JointLimits&) {
         ManipulabilityCostConfig c;
         r.read("weight", c.weight, 0, 1e9);
         r.read("threshold", c.threshold, 1e-6, 1);
         return std::make_unique<ManipulabilityCost>(c);
       }},
      {"stop", [](const YamlReader& r, const RolloutKinematics&, const JointLimits&) {
         StopCostConfig c;
         r.read("weight", c.weight, 0, 1e9);
         r.read("deceleration", c.deceleration, 1e-3, 100);
         return std::make_unique<StopCost>(c);
       }},
  };
  return list;
}

}  // namespace

const std::vector<std::string>& costTermNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& entry : registry()) n.push_back(entry.first);
    return n;
  }();
  return names;
}

std::vector<std::unique_ptr<CostTerm>> makeCostTerms(const YamlReader* costs, const RolloutKinematics& kin,
                                                     const JointLimits& limits) {
  std::vector<std::unique_ptr<CostTerm>> terms;
  for (const auto& [name, make] : registry()) {
    const YamlReader block = costs && costs->has(name) ? costs->child(name) : YamlReader::fromString("{}", "defaults");
    bool enabled = true;
    block.read("enabled", enabled);
    std::unique_ptr<CostTerm> term = make(block, kin, limits);
    block.finish();
    if (enabled) terms.push_back(std::move(term));
  }
  if (costs) costs->finish();
  return terms;
}

}  // namespace handover
