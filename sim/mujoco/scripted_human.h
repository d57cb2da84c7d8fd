#pragma once
// The human giver in the MuJoCo world: moves the mocap hand along HumanMotion, holds the object with the
// grip weld, and lets go by HandoverSim's rule: once both gripper fingers have touched the object for
// the scenario's release time (0.1 s). It never lets go otherwise. Triggers: the rotation starts when
// any robot joint moves faster than the scenario's threshold; the push starts at the first robot-object
// contact and goes along the gripper's approach axis, into the gripper. A scenario's let_go_at_s makes the
// human let go at that time regardless (failure tests).
#include <vector>

#include "sim/mujoco/handover_monitor.h"
#include "sim/scenario/human_motion.h"
#include "sim/mujoco/world.h"

namespace handover {

class ScriptedHuman {
 public:
  // All three must outlive the human. Registers a control hook on `world`.
  ScriptedHuman(World& world, const Scenario& scenario, const HandoverMonitor& monitor);
  ScriptedHuman(const ScriptedHuman&) = delete;
  ScriptedHuman& operator=(const ScriptedHuman&) = delete;

  const HumanMotion& motion() const { return motion_; }
  HumanMotion& motion() { return motion_; }
  bool holding() const;
  double releaseTime() const { return release_time_; }  // -1 while holding
  // Lets go now, whatever the gripper does (failure tests).
  void letGo();
  // Puts hand and object where the script has them at time t, at rest (rendering a still scene).
  void placeAt(double t);
  // The palm's pose now (the mocap body), and the object pose where the hand holds it (the weld's target).
  Pose palmPose() const;
  Pose heldObjectPose() const;

 private:
  void control();
  Pose T_palm_object_;
  World& world_;
  const Scenario& scenario_;
  const HandoverMonitor& monitor_;
  HumanMotion motion_;
  int mocap_, weld_, object_qpos_, object_dof_, tcp_site_;
  std::vector<int> robot_dofs_;
  double release_time_ = -1;
};

}  // namespace handover
