// The real-robot program's loop on the mock backend: the MPC in its own thread (lockstep: the same as
// planning inline, and deterministic), the watchdog's controlled stop when the MPC's plans are late or
// the loop misses periods, and a stop that ends at rest with motion_finished.
#include <gtest/gtest.h>

#include <cstdio>
#include <thread>

#include "controller/robot/control_loop.h"
#include "app/robot/robot_session.h"
#include "controller/collision/collision_model.h"
#include "controller/common/scenes_dir.h"
#include "controller/mpc/mpc_controller.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

struct NoFrames final : FrameSource {
  bool poll(double, CapturedFrame&) override { return false; }
  bool ended(double) const override { return true; }
};
struct NoHands final : HandTrackSource {
  bool poll(double, HandObservation&) override { return false; }
};

class RobotSessionTest : public ::testing::Test {
 protected:
  RobotSessionTest()
      : urdf(loadUrdfFile(pandaUrdfPath(kScenes))),
        chain(KinematicChain::fromUrdf(urdf)),
        collision(CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain)) {}

  // Runs a session to its end with `loop`; returns the robot's final state.
  RobotState runSession(const EpisodeConfig& config, const std::string& method, PlannerThreading threading,
                        const RobotSessionOptions& options, ControlLoop& loop, RobotSessionResult& result) {
    MockRobot robot(chain, pandaHome());
    robot.configure();
    robot.activate();
    const auto names = chain.jointNames();
    VisionStack vision(config.vision, urdf, std::vector<std::string>(names.begin(), names.end()));
    HandoverPipeline pipeline(config.pipeline, methodByName(method), chain, collision, robot, robot, PipelineScene{}, 3, threading);
    RobotSession session(config, pipeline, robot, robot, frames, hands, vision, options);
    loop.run([&] { return session.step(); });
    result = session.result();
    RobotState s;
    robot.read(s);
    return s;
  }

  UrdfModel urdf;
  KinematicChain chain;
  CollisionModel collision;
  NoFrames frames;
  NoHands hands;
};

// An MPC far too slow for its 20 ms steps (200 iterations per step): its plans are late, and after two
// late steps in a row the watchdog brings the robot to rest.
TEST_F(RobotSessionTest, WatchdogStopsTheRobotWhenTheMpcMissesTwoSteps) {
  EpisodeConfig config;
  config.pipeline.mppi.iterations_per_step = 200;
  RobotSessionOptions options;
  options.lockstep = false;
  options.wall_clock = false;  // only the MPC's lateness is watched here
  MockControlLoop loop(0.001, true);
  RobotSessionResult r;
  const RobotState end = runSession(config, "mpc", PlannerThreading::kThreaded, options, loop, r);
  EXPECT_EQ(r.outcome, "stopped");
  EXPECT_NE(r.reason.find("the MPC's plan was late for 2 control steps in a row"), std::string::npos) << r.reason;
  EXPECT_LT(r.duration_s, 0.5);  // two 20 ms steps, then the stop
  EXPECT_GE(r.late_plan_steps, 2);
  EXPECT_EQ(r.rejected_commands, 0);
  EXPECT_EQ(end.dq_d.cwiseAbs().maxCoeff(), 0.0);
}

// A loop that stalls for 10 ms (ten periods): the watchdog stops the robot with the limits respected.
TEST_F(RobotSessionTest, WatchdogStopsTheRobotWhenTheLoopMissesPeriods) {
  struct StallingLoop final : ControlLoop {
    void run(const std::function<bool()>& step) override {
      for (int k = 0; step(); ++k) {
        std::this_thread::sleep_for(std::chrono::microseconds(k == 300 ? 10000 : 100));
      }
    }
  } loop;
  RobotSessionOptions options;
  options.lockstep = false;
  options.wall_clock = true;
  RobotSessionResult r;
  const RobotState end = runSession(EpisodeConfig{}, "attractor", PlannerThreading::kThreaded, options, loop, r);
  EXPECT_EQ(r.outcome, "stopped");
  EXPECT_NE(r.reason.find("watchdog: the loop missed"), std::string::npos) << r.reason;
  EXPECT_GE(r.max_loop_gap_ms, 3.0);
  EXPECT_EQ(r.rejected_commands, 0);
  EXPECT_EQ(end.dq_d.cwiseAbs().maxCoeff(), 0.0);
}

// The time limit ends a session with the same controlled stop.
TEST_F(RobotSessionTest, TimeLimitEndsAtRest) {
  RobotSessionOptions options;
  options.time_limit_s = 0.3;
  MockControlLoop loop(0.001, false);
  RobotSessionResult r;
  const RobotState end = runSession(EpisodeConfig{}, "mpc", PlannerThreading::kThreadedLockstep, options, loop, r);
  EXPECT_EQ(r.outcome, "time_limit");
  EXPECT_EQ(r.late_plan_steps, 0);
  EXPECT_GE(r.duration_s, 0.3);
  EXPECT_EQ(end.dq_d.cwiseAbs().maxCoeff(), 0.0);
}

// Threaded in lockstep, the MPC drives the arm to a joint goal as inline planning does (a step later),
// and the same run gives the same motion.
TEST_F(RobotSessionTest, LockstepThreadedMpcReachesAJointGoalDeterministically) {
  auto drive = [&](PlannerThreading threading) {
    MppiConfig mc;
    mc.seed = 5;
    Mppi mppi(chain, collision, mc);
    MockRobot robot(chain, pandaHome());
    robot.configure();
    robot.activate();
    MpcController mpc(mppi, chain.limits(), robot.period(), threading);
    MpcGoals goals;
    Vec7 goal = pandaHome();
    goal[0] += 0.4;
    goal[3] += 0.3;
    goals.q_goal = goal;
    RobotState s;
    robot.read(s);
    mpc.reset(s);
    for (int k = 0; k < 5000; ++k) {
      robot.read(s);
      EXPECT_EQ(robot.write(mpc.update(goals)), ReturnType::kOk) << robot.lastError();
    }
    robot.read(s);
    EXPECT_EQ(mpc.lateSteps(), 0);
    return std::make_pair(Vec7(s.q), (s.q - goal).cwiseAbs().maxCoeff());
  };
  const auto [q_inline, error_inline] = drive(PlannerThreading::kInline);
  const auto [q_threaded, error_threaded] = drive(PlannerThreading::kThreadedLockstep);
  const auto [q_again, error_again] = drive(PlannerThreading::kThreadedLockstep);
  EXPECT_LT(error_inline, 0.05) << error_inline;
  EXPECT_LT(error_threaded, 0.05) << error_threaded;
  EXPECT_EQ(q_threaded, q_again);
}

}  // namespace
}  // namespace handover
