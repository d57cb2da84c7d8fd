#include "sim/mujoco/handover_world.h"

#include "sim/mjcf/handover_mjcf.h"
#include "sim/mjcf/human_names.h"
#include "sim/mujoco/mj_pose.h"

namespace handover {

std::unique_ptr<HandoverWorld> HandoverWorld::create(const Scenario& scenario, const SceneConfig& scene) {
  std::unique_ptr<HandoverWorld> w(new HandoverWorld());
  w->scenario_ = scenario;
  const Scenario& s = w->scenario_;
  // Start where the script starts (t = 0), so the weld's relative pose is exactly the holding way's.
  const HumanMotion initial(s);
  const Pose T_world_palm = initial.T_world_palm(0.0);
  SceneConfig config = scene;
  config.finger_tiles = config.finger_tiles || s.object.mesh.has_value();
  config.extra_mjcf.push_back(objectMjcf(s.object, T_world_palm * s.holdingWay().T_object_palm().inverse()));
  config.extra_mjcf.push_back(humanHandMjcf(s.hand, s.holdingWay().grip, T_world_palm));
  config.extra_mjcf.push_back(gripWeldMjcf());
  w->world_ = World::fromXml(buildSceneMjcf(config), s.source);
  w->object_body_ = w->world_->id(mjOBJ_BODY, human::kObjectBody);
  w->monitor_ = std::make_unique<HandoverMonitor>(*w->world_);
  w->human_ = std::make_unique<ScriptedHuman>(*w->world_, s, *w->monitor_);
  return w;
}

Pose HandoverWorld::objectPose() const {
  const mjData* d = world_->data();
  return poseFromMj(d->xpos + 3 * object_body_, d->xquat + 4 * object_body_);
}

}  // namespace handover
