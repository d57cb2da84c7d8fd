// The libfranka backend, where libfranka is installed: the state conversion, a refused connection as
// bad input, and (when libfranka's source tree is given, for its mock of the robot's network protocol)
// reading the robot, the control loop sending exactly the validated velocities, and a reflex ending it
// as kError with the last state kept.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/robot/franka/franka_robot.h"
#include "controller/robot/panda_constants.h"
#ifdef HANDOVER_FRANKA_MOCK_SERVER
#include "mock_server.h"  // libfranka's test/: its mock of the robot's side of the FCI protocol
#endif

namespace handover {
namespace {

const KinematicChain& chain() {
  static const KinematicChain c = KinematicChain::fromUrdfFile(pandaUrdfPath(HANDOVER_TEST_SCENES_DIR));
  return c;
}

TEST(FrankaBackend, ConvertsTheRobotStateWithOurTcp) {
  franka::RobotState s{};
  const Vec7 q = pandaHome();
  for (int j = 0; j < 7; ++j) {
    s.q[j] = q[j];
    s.dq[j] = 0.01 * j;
    s.tau_J[j] = -j;
  }
  s.O_F_ext_hat_K = {1, 2, 3, 0.1, 0.2, 0.3};
  s.time = franka::Duration(2500);
  const RobotState r = fromFranka(s, chain(), 2.0);
  EXPECT_EQ(r.q, q);
  EXPECT_DOUBLE_EQ(r.dq[3], 0.03);
  EXPECT_DOUBLE_EQ(r.tau_J[6], -6);
  EXPECT_TRUE(r.O_T_EE.isApprox(chain().tipPose(q)));
  EXPECT_DOUBLE_EQ(r.O_F_ext_hat_K[2], 3);
  EXPECT_DOUBLE_EQ(r.time, 0.5);
  EXPECT_EQ(r.F_ft_sensor.norm(), 0.0);
}

TEST(FrankaBackend, AnAddressWithoutARobotIsAnInputErrorNamingIt) {
  try {
    FrankaRobot robot("127.0.0.1", chain(), franka::RealtimeConfig::kIgnore);  // nothing listens there
    FAIL() << "connected to nothing";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--robot-ip");
    EXPECT_EQ(e.key(), "127.0.0.1");
    EXPECT_NE(e.reason().find("libfranka cannot connect"), std::string::npos) << e.what();
  }
}

#ifdef HANDOVER_FRANKA_MOCK_SERVER
namespace rbk = research_interface::robot;
using rbk::Move;

void idle(rbk::RobotState& s) {
  for (int j = 0; j < 7; ++j) s.q[j] = pandaHome()[j];
  s.motion_generator_mode = rbk::MotionGeneratorMode::kIdle;
  s.controller_mode = rbk::ControllerMode::kJointImpedance;
  s.robot_mode = rbk::RobotMode::kIdle;
}
void moving(rbk::RobotState& s) {
  idle(s);
  s.motion_generator_mode = rbk::MotionGeneratorMode::kJointVelocity;
  s.robot_mode = rbk::RobotMode::kMove;
}

TEST(FrankaBackendMockServer, ControlLoopSendsTheValidatedVelocities) {
  RobotMockServer server;
  FrankaRobot robot("127.0.0.1", chain(), franka::RealtimeConfig::kIgnore);
  server.onSendUDP<rbk::RobotState>(idle).spinOnce();
  ASSERT_EQ(robot.configure(), ReturnType::kOk) << robot.lastError();
  RobotState state;
  ASSERT_EQ(robot.read(state), ReturnType::kOk);
  EXPECT_TRUE(state.q.isApprox(pandaHome()));
  ASSERT_EQ(robot.activate(), ReturnType::kOk);

  std::atomic_flag send = ATOMIC_FLAG_INIT;
  send.test_and_set();
  uint32_t move_id = 0;
  server.onSendUDP<rbk::RobotState>(idle)
      .spinOnce()
      .waitForCommand<Move>(
          [&](const Move::Request& request) {
            EXPECT_EQ(request.motion_generator_mode, Move::MotionGeneratorMode::kJointVelocity);
            server
                .doForever([&] {
                  const bool go_on = send.test_and_set();
                  if (go_on) {
                    server.onSendUDP<rbk::RobotState>(moving);
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                  }
                  return go_on;
                })
                .onSendUDP<rbk::RobotState>(idle)
                .sendResponse<Move>(move_id, [] { return Move::Response(Move::Status::kSuccess); });
            return Move::Response(Move::Status::kMotionStarted);
          },
          &move_id)
      .spinOnce();

  // Four velocity commands ramping up within the jerk limit, then one at rest that finishes the motion.
  std::vector<double> sent;
  int k = 0;
  const ReturnType ran = robot.run([&] {
    robot.read(state);
    JointVelocities command;
    if (k < 4) command.dq.setConstant(0.0005 * (k + 1));
    command.motion_finished = k == 4;
    EXPECT_EQ(robot.write(command), ReturnType::kOk) << robot.lastError();
    sent.push_back(command.dq[0]);
    if (++k == 5) send.clear();
    return k < 5;
  });
  EXPECT_EQ(ran, ReturnType::kOk) << robot.lastError();
  EXPECT_EQ(k, 5);
  for (int i = 0; i < 4; ++i)
    server
        .onReceiveRobotCommand([expected = sent[i], i](const rbk::RobotCommand& c) {
          for (int j = 0; j < 7; ++j) EXPECT_DOUBLE_EQ(c.motion.dq_c[j], expected) << "command " << i;
        })
        .spinOnce();
  server.ignoreUdpBuffer();
}

// (Queuing states in motion before the abort hung libfranka's mock server here, so the reflex comes with
// the motion's start.)
TEST(FrankaBackendMockServer, AReflexEndsTheLoopAsAnErrorKeepingTheLastState) {
  RobotMockServer server;
  FrankaRobot robot("127.0.0.1", chain(), franka::RealtimeConfig::kIgnore);
  server.onSendUDP<rbk::RobotState>(idle).spinOnce();
  ASSERT_EQ(robot.configure(), ReturnType::kOk);
  ASSERT_EQ(robot.activate(), ReturnType::kOk);
  uint32_t move_id = 0;
  server.onSendUDP<rbk::RobotState>(idle)
      .spinOnce()
      .waitForCommand<Move>(
          [&](const Move::Request&) {
            server
                .onSendUDP<rbk::RobotState>([](rbk::RobotState& s) {
                  idle(s);
                  s.q[0] = 0.25;  // where the reflex stopped it
                  s.reflex_reason[0] = true;
                  s.robot_mode = rbk::RobotMode::kReflex;
                })
                .sendResponse<Move>(move_id, [] { return Move::Response(Move::Status::kReflexAborted); });
            return Move::Response(Move::Status::kMotionStarted);
          },
          &move_id)
      .spinOnce();
  int calls = 0;
  const ReturnType ran = robot.run([&] {
    RobotState s;
    robot.read(s);
    robot.write(JointVelocities{});
    ++calls;
    return true;
  });
  EXPECT_EQ(ran, ReturnType::kError);
  EXPECT_NE(robot.lastError().find("libfranka: Move command aborted: motion aborted by reflex"), std::string::npos)
      << robot.lastError();
  // libfranka threw before the first period, so the state kept is the last it delivered: configure()'s.
  EXPECT_EQ(calls, 0);
  EXPECT_DOUBLE_EQ(robot.lastFrankaState().q[3], pandaHome()[3]);
  RobotState kept;
  EXPECT_EQ(robot.read(kept), ReturnType::kOk);
  EXPECT_TRUE(kept.q.isApprox(pandaHome()));
  server.ignoreUdpBuffer();
}

#endif

}  // namespace
}  // namespace handover
