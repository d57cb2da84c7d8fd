// The robot interface contract, on the mock backend: lifecycle, mirroring, and the safety rules.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller/kinematics/kinematic_chain.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"

namespace handover {
namespace {

// Speeds joint `j` up with jerk `jerk` (acceleration capped at `acc_cap`) until the robot refuses a command.
ReturnType rampUntilRefused(RobotHardware& robot, int j, double jerk, double acc_cap) {
  JointVelocities cmd;
  double a = 0;
  for (int steps = 0; steps < 100000; ++steps) {
    a = std::min(a + jerk * robot.period(), acc_cap);
    cmd.dq[j] += a * robot.period();
    if (robot.write(cmd) != ReturnType::kOk) return ReturnType::kError;
  }
  return ReturnType::kOk;
}

class MockRobotTest : public ::testing::Test {
 protected:
  MockRobotTest()
      : chain_(KinematicChain::fromUrdfFile(std::string(HANDOVER_TEST_SCENES_DIR) + "/panda/panda.urdf")),
        robot_(chain_, pandaHome()) {}
  void activate() {
    ASSERT_EQ(robot_.configure(), ReturnType::kOk);
    ASSERT_EQ(robot_.activate(), ReturnType::kOk);
  }
  KinematicChain chain_;
  MockRobot robot_;
};

TEST_F(MockRobotTest, LifecycleOrderIsEnforced) {
  RobotState s;
  EXPECT_EQ(robot_.read(s), ReturnType::kError);
  EXPECT_EQ(robot_.write(JointVelocities{}), ReturnType::kError);
  EXPECT_EQ(robot_.activate(), ReturnType::kError);
  EXPECT_EQ(robot_.configure(), ReturnType::kOk);
  EXPECT_EQ(robot_.lifecycle(), Lifecycle::kInactive);
  EXPECT_EQ(robot_.write(JointVelocities{}), ReturnType::kError);
  EXPECT_EQ(robot_.activate(), ReturnType::kOk);
  EXPECT_EQ(robot_.write(JointVelocities{}), ReturnType::kOk);
  EXPECT_EQ(robot_.deactivate(), ReturnType::kOk);
  EXPECT_EQ(robot_.write(JointVelocities{}), ReturnType::kError);
}

TEST_F(MockRobotTest, CommandsAreMirroredToState) {
  activate();
  // A smooth ramp of joint 1's velocity: acceleration 1 rad/s^2, reached with small jerk.
  JointVelocities cmd;
  RobotState s;
  double v = 0;
  for (int k = 1; k <= 500; ++k) {
    v = std::min(1.0, k * 0.001) * 0.5;  // jerk 1000 rad/s^3 for 1 ms then constant accel 0.5 rad/s^2
    cmd.dq[0] = v;
    ASSERT_EQ(robot_.write(cmd), ReturnType::kOk) << robot_.lastError();
  }
  ASSERT_EQ(robot_.read(s), ReturnType::kOk);
  EXPECT_DOUBLE_EQ(s.dq[0], v);
  EXPECT_DOUBLE_EQ(s.dq_d[0], v);
  EXPECT_NEAR(s.q[0], pandaHome()[0] + 0.5 * 0.5 * 0.5 * 0.5, 1e-3);
  EXPECT_NEAR(s.time, 0.5, 1e-9);
  EXPECT_TRUE(s.O_T_EE.isApprox(chain_.tipPose(s.q)));
}

TEST_F(MockRobotTest, NonFiniteCommandIsRejectedAndRobotHolds) {
  activate();
  RobotState before, after;
  robot_.read(before);
  JointVelocities cmd;
  cmd.dq[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(robot_.write(cmd), ReturnType::kError);
  EXPECT_NE(robot_.lastError().find("non-finite"), std::string::npos);
  robot_.read(after);
  EXPECT_TRUE(after.command_rejected);
  EXPECT_TRUE(after.q.allFinite());
  EXPECT_EQ(after.q, before.q);
  EXPECT_EQ(after.dq, Vec7::Zero());
  JointPositions pos;
  pos.q = before.q;
  pos.q[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(robot_.write(pos), ReturnType::kError);
}

TEST_F(MockRobotTest, EachLimitIsEnforcedAndNamed) {
  activate();
  RobotState s;
  robot_.read(s);
  const JointLimits& L = chain_.limits();
  struct Case {
    int joint;
    double velocity;
    const char* what;
  };
  // From rest, one step to velocity v means acceleration v/dt and jerk v/dt^2.
  for (const Case& c : {Case{1, L.dddq_max[1] * 1e-6 * 1.01, "jerk"}}) {
    JointVelocities cmd;
    cmd.dq[c.joint] = c.velocity;
    EXPECT_EQ(robot_.write(cmd), ReturnType::kError);
    EXPECT_NE(robot_.lastError().find(c.what), std::string::npos) << robot_.lastError();
    EXPECT_NE(robot_.lastError().find("joint 2"), std::string::npos) << robot_.lastError();
  }
  // Just inside the jerk limit is accepted.
  JointVelocities ok;
  ok.dq[1] = L.dddq_max[1] * 1e-6 * 0.99;
  EXPECT_EQ(robot_.write(ok), ReturnType::kOk) << robot_.lastError();
}

TEST_F(MockRobotTest, AccelerationVelocityAndPositionLimits) {
  activate();
  const JointLimits& L = chain_.limits();
  // Ramp joint 6 with nearly the largest jerk allowed until acceleration would pass its limit.
  EXPECT_EQ(rampUntilRefused(robot_, 5, 0.99 * L.dddq_max[5], 2 * L.ddq_max[5]), ReturnType::kError);
  EXPECT_NE(robot_.lastError().find("acceleration"), std::string::npos) << robot_.lastError();

  // Position: joint 4's upper limit is -0.0698; walk toward it within the other limits.
  MockRobot robot2(chain_, (Vec7() << 0, 0, 0, -0.0698 - 0.0001, 0, 1.5, 0).finished());
  robot2.configure();
  robot2.activate();
  JointPositions step;
  RobotState s;
  robot2.read(s);
  step.q = s.q;
  step.q[3] += 0.0002;  // jumps past the limit
  EXPECT_EQ(robot2.write(step), ReturnType::kError);
  EXPECT_NE(robot2.lastError().find("joint 4 position"), std::string::npos) << robot2.lastError();
  robot2.read(s);
  EXPECT_LE(s.q[3], L.q_max[3]);
}

TEST_F(MockRobotTest, VelocityLimitRejected) {
  activate();
  const JointLimits& L = chain_.limits();
  // Within jerk and acceleration limits, speed up joint 1 until it would pass 2.175 rad/s.
  EXPECT_EQ(rampUntilRefused(robot_, 0, 0.5 * L.dddq_max[0], 0.9 * L.ddq_max[0]), ReturnType::kError);
  EXPECT_NE(robot_.lastError().find("joint 1 velocity"), std::string::npos) << robot_.lastError();
  RobotState s;
  robot_.read(s);
  EXPECT_LE(std::abs(s.dq[0]), L.dq_max[0]);
  EXPECT_EQ(s.dq, Vec7::Zero());  // holding still after the refusal
}

TEST_F(MockRobotTest, MotionFinishedMustBeAtRest) {
  activate();
  JointVelocities cmd;
  cmd.dq[0] = 1e-4;
  cmd.motion_finished = true;
  EXPECT_EQ(robot_.write(cmd), ReturnType::kError);
  cmd.dq[0] = 0;
  EXPECT_EQ(robot_.write(cmd), ReturnType::kOk);
}

TEST_F(MockRobotTest, GripperFollowsLibfrankaRules) {
  robot_.setObjectWidth(0.05);
  EXPECT_TRUE(robot_.grasp(0.05, 0.1, 40));
  EXPECT_TRUE(robot_.readOnce().is_grasped);
  EXPECT_TRUE(robot_.grasp(0.03, 0.1, 40));  // object wider than expected + epsilon: not grasped
  EXPECT_FALSE(robot_.readOnce().is_grasped);
  EXPECT_FALSE(robot_.readOnce().last_action_succeeded);
  EXPECT_FALSE(robot_.move(0.09, 0.1));   // beyond max width
  EXPECT_FALSE(robot_.move(0.04, 0.5));   // beyond max speed
  EXPECT_FALSE(robot_.grasp(0.04, 0.1, 500));
  EXPECT_FALSE(robot_.move(std::nan(""), 0.1));
  EXPECT_TRUE(robot_.move(0.08, 0.1));
  EXPECT_DOUBLE_EQ(robot_.readOnce().width, 0.08);
}

}  // namespace
}  // namespace handover
