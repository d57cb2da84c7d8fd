// A held object does not creep out of the grasp while the arm carries it: the banana pinched on its
// rounded tip (the pads' normals tilt along it, wedging it out unless friction holds), carried for 4 s as
// the task carries an object to its place. This decides the noslip solver's iterations (world.xml):
// with 4 the banana moved 6.5 mm, with 16 0.17 mm.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/kinematics/kinematic_chain.h"
#include "sim/mjcf/handover_mjcf.h"
#include "sim/mjcf/human_names.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/scenario/object_spec.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;
constexpr double kPi = 3.14159265358979323846;

double bump(double V, double T, double t) { return t < 0 || t > T ? 0.0 : V * (1 - std::cos(2 * kPi * t / T)) / 2; }

TEST(HeldObject, BananaPinchedOnItsTaperDoesNotCreepWhileCarried) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  const Pose T_tcp = chain.tipPose(pandaHome());
  // Lying along the TCP's x (across the closing direction, TCP y), the TCP on the end capsule's axis at
  // its end point (x = 0.088; radius 14 mm, the cap beyond it), 15 mm below the TCP (inside the pads).
  Pose T_object = Pose::Identity();
  T_object.linear().col(0) = T_tcp.linear().col(0);
  T_object.linear().col(2) = -T_tcp.linear().col(2);
  T_object.linear().col(1) = T_object.linear().col(2).cross(T_object.linear().col(0));
  T_object.translation() = T_tcp.translation() - T_object.linear() * Eigen::Vector3d(0.088, 0.0167, 0) - 0.015 * T_tcp.linear().col(2);
  SceneConfig config;
  config.scenes_dir = kScenes;
  config.extra_mjcf.push_back(objectMjcf(loadObjectSpec(kScenes, "banana"), T_object));
  auto world = World::fromXml(buildSceneMjcf(config), "banana scene");
  world->model()->opt.gravity[2] = 0;  // floating until grasped
  SimRobot robot(*world, chain);
  ASSERT_EQ(robot.configure(), ReturnType::kOk);
  ASSERT_EQ(robot.activate(), ReturnType::kOk);
  RobotState state;
  auto cycle = [&](const JointVelocities& cmd) {
    robot.read(state);
    ASSERT_EQ(robot.write(cmd), ReturnType::kOk) << robot.lastError();
    world->step();
  };
  ASSERT_TRUE(robot.grasp(0.025, 0.1, 40.0));
  for (int i = 0; i < 1500 && robot.readOnce().busy; ++i) cycle({});
  ASSERT_TRUE(robot.readOnce().is_grasped) << "width " << robot.readOnce().width;
  world->model()->opt.gravity[2] = -9.81;
  for (int i = 0; i < 300; ++i) cycle({});
  const int body = world->id(mjOBJ_BODY, human::kObjectBody);
  auto inTcp = [&] {
    return Eigen::Vector3d(robot.tcpPoseTruth().inverse() * Eigen::Map<const Eigen::Vector3d>(world->data()->xpos + 3 * body));
  };
  const Eigen::Vector3d p0 = inTcp();
  const double w0 = robot.readOnce().width;
  // Carried: shoulder and wrist turning slowly back and forth, 4 s.
  const double dt = world->timestep();
  for (int k = 0; k * dt < 4.0; ++k) {
    const double t = (k + 1) * dt;
    JointVelocities cmd;
    cmd.dq[0] = t <= 2 ? bump(0.6, 2, t) : -bump(0.6, 2, t - 2);
    cmd.dq[5] = t <= 2 ? -bump(0.4, 2, t) : bump(0.4, 2, t - 2);
    cycle(cmd);
  }
  const double creep = (inTcp() - p0).norm(), narrowing = w0 - robot.readOnce().width;
  std::printf("banana carried 4 s: moved %.2f mm in the grasp, the width narrowed %.2f mm (from %.2f mm)\n", 1e3 * creep,
              1e3 * narrowing, 1e3 * w0);
  EXPECT_LT(creep, 0.001);
  EXPECT_LT(std::abs(narrowing), 0.0005);
  EXPECT_TRUE(robot.readOnce().is_grasped);
}

}  // namespace
}  // namespace handover
