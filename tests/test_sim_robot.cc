// SimRobot: the MuJoCo Panda behind the robot interface. Tracking, the flange F/T sensor, the gripper.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller/kinematics/kinematic_chain.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;
constexpr double kPi = 3.14159265358979323846;
constexpr double kBoxMass = 0.4;  // kg
constexpr double kBoxHalf[3] = {0.025, 0.025, 0.03};

// A 0.4 kg box standing on a thin pedestal, centred between the open fingers at home.
std::string boxOnPedestal(const Eigen::Vector3d& p) {
  const double bottom = p.z() - kBoxHalf[2];
  return "<mujoco><worldbody>"
         "<geom name='pedestal' type='box' pos='" + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
         std::to_string(bottom / 2) + "' size='0.015 0.015 " + std::to_string(bottom / 2) + "' rgba='0.3 0.3 0.8 1'/>"
         "<body name='box' pos='" + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "'>"
         "<freejoint/><geom name='box' type='box' size='0.025 0.025 0.03' mass='" + std::to_string(kBoxMass) +
         "' friction='1 0.02 0.0001' condim='4' rgba='0.9 0.6 0.1 1'/></body>"
         "</worldbody></mujoco>";
}

class SimRobotTest : public ::testing::Test {
 protected:
  explicit SimRobotTest(bool with_box = false)
      : chain_(KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf")) {
    SceneConfig config;
    config.scenes_dir = kScenes;
    if (with_box) config.extra_mjcf.push_back(boxOnPedestal(chain_.tipPose(pandaHome()).translation()));
    world_ = World::fromXml(buildSceneMjcf(config), "test scene");
    robot_ = std::make_unique<SimRobot>(*world_, chain_);
    EXPECT_EQ(robot_->configure(), ReturnType::kOk);
    EXPECT_EQ(robot_->activate(), ReturnType::kOk);
  }

  // One period: read, write, step. Returns the write's result.
  ReturnType cycle(const JointVelocities& cmd) {
    robot_->read(state_);
    const ReturnType r = robot_->write(cmd);
    world_->step();
    return r;
  }
  void hold(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / world_->timestep()));
    for (int i = 0; i < n; ++i) EXPECT_EQ(cycle(JointVelocities{}), ReturnType::kOk) << robot_->lastError();
  }

  KinematicChain chain_;
  std::unique_ptr<World> world_;
  std::unique_ptr<SimRobot> robot_;
  RobotState state_;
};

// A velocity bump v(t) = V (1 - cos(2 pi t / T)) / 2: smooth, zero at both ends, bounded jerk.
double bump(double V, double T, double t) { return t < 0 || t > T ? 0.0 : V * (1 - std::cos(2 * kPi * t / T)) / 2; }

TEST_F(SimRobotTest, HoldsHomeStillUnderGravity) {
  hold(1.0);
  robot_->read(state_);
  EXPECT_LT((state_.q - pandaHome()).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT(state_.dq.cwiseAbs().maxCoeff(), 1e-4);
  // Gravity is compensated, so the joints carry the arm's weight in tau_J.
  EXPECT_GT(std::abs(state_.tau_J[1]), 1.0);
  EXPECT_NEAR(state_.time, 1.0, 1e-9);
  EXPECT_EQ(world_->data()->ncon, 0) << "the robot at home touches itself or the table";
}

// Tolerance stated: measured joint positions within 2 mrad of the commanded setpoint and velocities
// within 0.02 rad/s of the command, on every joint, at every millisecond of a 2 s profile.
TEST_F(SimRobotTest, TracksASmoothJointVelocityProfile) {
  const Vec7 amplitude = (Vec7() << 0.6, -0.4, 0.5, 0.5, -0.8, 0.7, 1.0).finished();
  const double T = 2.0, dt = world_->timestep();
  double max_q_err = 0, max_dq_err = 0;
  for (int k = 0; k * dt < T; ++k) {
    JointVelocities cmd;
    for (int i = 0; i < kDof; ++i) cmd.dq[i] = bump(amplitude[i], T, (k + 1) * dt);
    ASSERT_EQ(cycle(cmd), ReturnType::kOk) << robot_->lastError();
    RobotState s;
    robot_->read(s);
    max_q_err = std::max(max_q_err, (s.q - s.q_d).cwiseAbs().maxCoeff());
    max_dq_err = std::max(max_dq_err, (s.dq - cmd.dq).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_q_err, 2e-3);
  EXPECT_LT(max_dq_err, 0.02);
  RecordProperty("max_q_err_rad", std::to_string(max_q_err));
  RecordProperty("max_dq_err_rad_s", std::to_string(max_dq_err));
  std::printf("tracking: max |q - q_d| = %.2e rad, max |dq - dq_cmd| = %.2e rad/s\n", max_q_err, max_dq_err);
}

// The effort limit bounds the servo's torque, its velocity term included, as commanded at each step's
// start: a 30 Nm push on the wrist (limit 12 Nm) turns it, the servo commanding its limit and no more.
// (The joint's damping, implicit, answers within the step beyond it, as with MuJoCo's implicit integrator.)
TEST_F(SimRobotTest, ServoTorqueStaysWithinTheEffortLimitDampingIncluded) {
  hold(0.1);
  robot_->read(state_);
  const double q7 = state_.q[6], limit = chain_.limits().tau_max[6];
  const int dof7 = world_->model()->jnt_dofadr[world_->id(mjOBJ_JOINT, chain_.jointNames()[6])];
  const int servo7 = world_->id(mjOBJ_ACTUATOR, "servo7");
  const double kv = world_->model()->dof_damping[dof7];
  world_->data()->qfrc_applied[dof7] = 30.0;
  double low = 1e9, high = 0;
  for (int i = 0; i < 100; ++i) {
    robot_->read(state_);
    const double dq_start = state_.dq[6];
    ASSERT_EQ(robot_->write(JointVelocities{}), ReturnType::kOk);
    world_->step();
    const double commanded = world_->data()->actuator_force[servo7] - kv * dq_start;
    if (i > 0) low = std::min(low, std::abs(commanded));
    high = std::max(high, std::abs(commanded));
  }
  world_->data()->qfrc_applied[dof7] = 0.0;
  robot_->read(state_);
  EXPECT_NEAR(high, limit, 1e-6) << "never beyond the limit";
  EXPECT_NEAR(low, limit, 1e-6) << "saturated from the second millisecond on";
  EXPECT_GT(state_.q[6] - q7, 0.3) << "the push overcomes the servo";
}

TEST_F(SimRobotTest, RejectedCommandsNeverReachTheActuators) {
  hold(0.1);
  robot_->read(state_);
  const Vec7 q0 = state_.q;
  JointVelocities bad;
  bad.dq[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(cycle(bad), ReturnType::kError);
  bad.dq[2] = 1.0;  // a velocity step: far beyond the acceleration and jerk limits
  EXPECT_EQ(cycle(bad), ReturnType::kError);
  EXPECT_NE(robot_->lastError().find("joint 3"), std::string::npos) << robot_->lastError();
  for (int i = 0; i < 500; ++i) cycle(bad);
  robot_->read(state_);
  EXPECT_TRUE(state_.command_rejected);
  EXPECT_LT((state_.q - q0).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_TRUE(std::isfinite(world_->data()->ctrl[0]));
}

TEST_F(SimRobotTest, TcpPoseFromTheModelMatchesTheSimulator) {
  const Vec7 amplitude = (Vec7() << 0.5, 0.3, -0.4, 0.4, 0.6, -0.5, 0.8).finished();
  for (int k = 0; k < 1000; ++k) {
    JointVelocities cmd;
    for (int i = 0; i < kDof; ++i) cmd.dq[i] = bump(amplitude[i], 1.0, (k + 1) * 1e-3);
    cycle(cmd);
  }
  world_->forward();
  robot_->read(state_);
  EXPECT_LT((state_.O_T_EE.translation() - robot_->tcpPoseTruth().translation()).norm(), 1e-9);
}

class SimRobotGraspTest : public SimRobotTest {
 protected:
  SimRobotGraspTest() : SimRobotTest(true) {}
  void removePedestal() {
    const int g = world_->id(mjOBJ_GEOM, "pedestal");
    world_->model()->geom_contype[g] = world_->model()->geom_conaffinity[g] = 0;
  }
  Eigen::Vector3d boxPosition() const {
    const int b = world_->id(mjOBJ_BODY, "box");
    return Eigen::Map<const Eigen::Vector3d>(world_->data()->xpos + 3 * b);
  }
  void graspBox() {
    hold(0.2);
    ASSERT_TRUE(robot_->grasp(0.05, 0.1, 40.0));
    double t = 0;
    while (robot_->readOnce().busy && t < 2.0) {
      hold(0.01);
      t += 0.01;
    }
    const GripperState g = robot_->readOnce();
    ASSERT_FALSE(g.busy);
    ASSERT_TRUE(g.last_action_succeeded) << "width " << g.width;
    ASSERT_TRUE(g.is_grasped);
    EXPECT_NEAR(g.width, 0.05, 0.002);
  }
};

TEST_F(SimRobotGraspTest, ForceTorqueSensorReadsThePayloadWeightWithin2Percent) {
  hold(0.5);
  robot_->read(state_);
  const Vec6 empty = state_.O_F_ext_hat_K;  // hand tared: nothing external yet
  EXPECT_LT(empty.head<3>().norm(), 0.02);
  graspBox();
  removePedestal();
  hold(1.5);
  robot_->read(state_);
  const double weight = kBoxMass * 9.81;
  const Vec6 F = state_.O_F_ext_hat_K - empty;
  std::printf("payload: F_ext = (%.4f, %.4f, %.4f) N, expected (0, 0, %.4f)\n", F[0], F[1], F[2], -weight);
  EXPECT_NEAR(F[2], -weight, 0.02 * weight);
  EXPECT_LT(F.head<2>().norm(), 0.02 * weight);
}

TEST_F(SimRobotGraspTest, GraspedBoxStaysInTheGripperWhileTheArmMovesAtHalfAMetrePerSecond) {
  graspBox();
  removePedestal();
  hold(0.3);
  const Pose T0 = robot_->tcpPoseTruth();
  const Eigen::Vector3d box_in_tcp0 = T0.inverse() * boxPosition();
  // Swing joint 1 through a smooth 1.8 rad/s bump (TCP about 0.31 m from its axis), then back.
  const double T = 2.0, dt = world_->timestep();
  double max_speed = 0, max_slip = 0;
  Eigen::Vector3d p_prev = T0.translation();
  for (int k = 0; k * dt < 2 * T; ++k) {
    const double t = (k + 1) * dt;
    JointVelocities cmd;
    cmd.dq[0] = t <= T ? bump(1.8, T, t) : -bump(1.8, T, t - T);
    ASSERT_EQ(cycle(cmd), ReturnType::kOk) << robot_->lastError();
    const Pose Tt = robot_->tcpPoseTruth();
    max_speed = std::max(max_speed, (Tt.translation() - p_prev).norm() / dt);
    p_prev = Tt.translation();
    max_slip = std::max(max_slip, (Tt.inverse() * boxPosition() - box_in_tcp0).norm());
  }
  std::printf("swing: peak TCP speed %.3f m/s, max box slip in the gripper %.2f mm\n", max_speed, max_slip * 1e3);
  EXPECT_GT(max_speed, 0.5);
  EXPECT_LT(max_slip, 0.005);
  EXPECT_TRUE(robot_->readOnce().is_grasped);
  EXPECT_GT(boxPosition().z(), 0.3);
}

TEST_F(SimRobotGraspTest, GraspOnNothingFailsAndMoveReachesItsWidth) {
  removePedestal();
  hold(1.0);  // the box falls away
  ASSERT_TRUE(robot_->grasp(0.05, 0.1, 40.0));
  hold(1.5);
  GripperState g = robot_->readOnce();
  EXPECT_FALSE(g.busy);
  EXPECT_FALSE(g.last_action_succeeded);
  EXPECT_FALSE(g.is_grasped);
  EXPECT_LT(g.width, 0.005);
  ASSERT_TRUE(robot_->move(0.06, 0.2));
  hold(1.0);
  g = robot_->readOnce();
  EXPECT_TRUE(g.last_action_succeeded);
  EXPECT_NEAR(g.width, 0.06, 0.001);
  EXPECT_FALSE(robot_->move(0.1, 0.1));
  EXPECT_FALSE(robot_->grasp(0.05, 0.1, 1000.0));
}

}  // namespace
}  // namespace handover
