#pragma once
// Shared by the human-side tests: scenarios from text and a robot that holds still or follows a command.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "controller/kinematics/kinematic_chain.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/sim_robot.h"

namespace handover::testing_support {

inline const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

inline Scenario scenario(const std::string& yaml) { return loadScenarioText(yaml, "test scenario", kScenes); }

// A handover world with the Panda driven through its robot interface, one period per physics step.
struct HandoverRig {
  explicit HandoverRig(const Scenario& s, const SimRobotConfig& robot_config = {})
      : chain(KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf")) {
    SceneConfig config;
    config.scenes_dir = kScenes;
    handover = HandoverWorld::create(s, config);
    robot = std::make_unique<SimRobot>(handover->world(), chain, robot_config);
    EXPECT_EQ(robot->configure(), ReturnType::kOk);
    EXPECT_EQ(robot->activate(), ReturnType::kOk);
  }
  World& world() { return handover->world(); }
  void step(const JointVelocities& command = {}) {
    robot->read(state);
    EXPECT_EQ(robot->write(command), ReturnType::kOk) << robot->lastError();
    world().step();
  }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / world().timestep()));
    for (int i = 0; i < n; ++i) step();
  }

  KinematicChain chain;
  std::unique_ptr<HandoverWorld> handover;
  std::unique_ptr<SimRobot> robot;
  RobotState state;
};

}  // namespace handover::testing_support
