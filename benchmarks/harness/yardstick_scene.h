#pragma once
// The project's unit of speed: one physics step of the robot scene, the Panda holding home through
// SimRobot, with the solver options pinned (implicit, elliptic cones, Newton 100 iterations, noslip 4,
// MuJoCo's own collision filter rather than the midphase),
// whatever the scene's are now, so that tuning scenes/world/world.xml does not move the unit. The
// micro-benchmarks report in it (BM_RobotScenePhysicsStep); `bench` measures it to estimate a suite.
#include <memory>

#include "controller/common/types.h"
#include "controller/kinematics/kinematic_chain.h"
#include "controller/robot/robot_state.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/mujoco/world.h"

namespace handover {

class YardstickScene {
 public:
  YardstickScene();
  void step();
  double timestep() const { return world_->timestep(); }

 private:
  std::unique_ptr<World> world_;
  std::unique_ptr<KinematicChain> chain_;
  std::unique_ptr<SimRobot> robot_;
  RobotState state_;
  JointVelocities command_;
};

// Wall seconds per yardstick step on this machine now, from at least `min_seconds` of stepping.
double measureYardstickStep(double min_seconds);

}  // namespace handover
