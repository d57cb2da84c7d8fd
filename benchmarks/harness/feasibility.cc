#include "benchmarks/harness/feasibility.h"

#include "controller/common/scenes_dir.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/scene_obstacles.h"
#include "sim/mujoco/world.h"

namespace handover {

ScenarioFeasibility scenarioFeasibility(const Scenario& scenario, const EpisodeConfig& config) {
  const std::string scenes = scenesDir();
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenes));
  const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(scenes), chain);
  static const BoxObstacle table = [] {
    const auto world = World::fromXml(buildSceneMjcf(SceneConfig{}), "default scene");
    return boxObstacleFromGeom(*world, "table_top");
  }();
  const GraspFeasibility feasibility(chain, collision, config.feasibility);
  return checkScenarioFeasibility(scenario, config.oracle, feasibility, config.pipeline.task.standoff_m, table);
}

nlohmann::json toJson(const ScenarioFeasibility& f) {
  nlohmann::json j;
  j["feasible"] = f.feasible;
  j["grasps"] = f.grasps;
  j["grasp_poses_checked"] = f.checked;
  if (f.feasible) {
    const Eigen::Quaterniond q(f.T_base_grasp.linear());
    const Eigen::Vector3d& p = f.T_base_grasp.translation();
    j["grasp_id"] = f.grasp_id;
    j["flipped"] = f.flipped;
    j["grasp_pose"] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
    j["q_standoff"] = std::vector<double>(f.reach.q_standoff.data(), f.reach.q_standoff.data() + kDof);
    j["q_grasp"] = std::vector<double>(f.reach.q_grasp.data(), f.reach.q_grasp.data() + kDof);
  } else {
    j["reason"] = f.reason;
  }
  return j;
}

}  // namespace handover
