#include "controller/mpc/cost_factory.h"

#include <stdexcept>

namespace handover {
namespace {

template <typename C>
void term(ConfigFields& f, const std::string& name, CostTermConfig<C>& c) {
  f.section(name, [&c](ConfigFields& block) {
    block.field("enabled", c.enabled);
    fields(block, c.params);
  });
}

// Every term in evaluation order: its name, its configuration and how to build it. The one list both
// the configuration and the construction follow.
template <typename Visit>
void forEachTerm(CostsConfig& c, Visit&& visit) {
  visit("pose_goal", c.pose_goal, [](const PoseGoalCostConfig& p, const RolloutKinematics&, const JointLimits&) {
    return std::make_unique<PoseGoalCost>(p);
  });
  visit("straight_line", c.straight_line, [](const StraightLineCostConfig& p, const RolloutKinematics&, const JointLimits&) {
    return std::make_unique<StraightLineCost>(p);
  });
  visit("joint_goal", c.joint_goal, [](const JointGoalCostConfig& p, const RolloutKinematics&, const JointLimits&) {
    return std::make_unique<JointGoalCost>(p);
  });
  visit("goal_velocity", c.goal_velocity, [](const GoalVelocityCostConfig& p, const RolloutKinematics&, const JointLimits&) {
    return std::make_unique<GoalVelocityCost>(p);
  });
  visit("table_collision", c.table_collision, [](const ObstacleCostConfig& p, const RolloutKinematics& kin, const JointLimits&) {
    return std::make_unique<SphereObstacleCost<TableShape>>("table_collision", kin, p);
  });
  visit("hand_collision", c.hand_collision, [](const ObstacleCostConfig& p, const RolloutKinematics& kin, const JointLimits&) {
    return std::make_unique<SphereObstacleCost<HandShape>>("hand_collision", kin, p);
  });
  visit("occlusion", c.occlusion, [](const OcclusionCostConfig& p, const RolloutKinematics& kin, const JointLimits&) {
    OcclusionShape shape;
    shape.radius = p.radius;
    return std::make_unique<SphereObstacleCost<OcclusionShape>>("occlusion", kin, p.obstacle, shape);
  });
  visit("self_collision", c.self_collision, [](const SelfCollisionCostConfig& p, const RolloutKinematics& kin, const JointLimits&) {
    return std::make_unique<SelfCollisionCost>(kin, p);
  });
  visit("joint_limits", c.joint_limits, [](const JointLimitCostConfig& p, const RolloutKinematics&, const JointLimits& limits) {
    return std::make_unique<JointLimitCost>(limits, p);
  });
  visit("manipulability", c.manipulability, [](const ManipulabilityCostConfig& p, const RolloutKinematics&, const JointLimits&) {
    return std::make_unique<ManipulabilityCost>(p);
  });
  visit("stop", c.stop, [](const StopCostConfig& p, const RolloutKinematics&, const JointLimits&) {
    return std::make_unique<StopCost>(p);
  });
}

}  // namespace

void fields(ConfigFields& f, OcclusionCostConfig& c) {
  fields(f, c.obstacle);
  f.field("radius", c.radius, 0, 1);
}

void fields(ConfigFields& f, CostsConfig& c) {
  forEachTerm(c, [&f](const char* name, auto& config, const auto&) { term(f, name, config); });
}

const std::vector<std::string>& costTermNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    CostsConfig c;
    forEachTerm(c, [&n](const char* name, const auto&, const auto&) { n.push_back(name); });
    return n;
  }();
  return names;
}

void setTermEnabled(CostsConfig& costs, const std::string& name, bool enabled) {
  bool found = false;
  forEachTerm(costs, [&](const char* term, auto& config, const auto&) {
    if (name == term) {
      config.enabled = enabled;
      found = true;
    }
  });
  if (!found) throw std::invalid_argument("unknown cost term '" + name + "'");
}

std::vector<std::unique_ptr<CostTerm>> makeCostTerms(const CostsConfig& costs, const RolloutKinematics& kin,
                                                     const JointLimits& limits) {
  std::vector<std::unique_ptr<CostTerm>> terms;
  CostsConfig c = costs;
  forEachTerm(c, [&](const char*, const auto& config, const auto& make) {
    if (config.enabled) terms.push_back(make(config.params, kin, limits));
  });
  return terms;
}

}  // namespace handover
