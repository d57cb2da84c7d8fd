// The real-robot program's loop on the mock backend: the MPC in its own thread (lockstep: the same as
// planning inline, and deterministic), the watchdog's controlled stop when the MPC's plans are late or
// the loop misses periods, and a stop that ends at rest with motion_finished.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <thread>

#include "controller/robot/control_loop.h"
#include "app/robot/robot_session.h"
#include "controller/collision/collision_model.h"
#include "controller/common/scenes_dir.h"
#include "controller/mpc/mpc_controller.h"
#include "controller/pipeline/speed_scale.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"

// Allocations made by the thread that set `counting` (the loop's), for the no-allocation test.
namespace {
thread_local bool counting = false;
std::atomic<long> allocations{0};
}  // namespace
// Not inlined: GCC's -Wmismatched-new-delete would see the malloc and free inside and warn at -O1.
__attribute__((noinline)) void* operator new(std::size_t n) {
  if (counting) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
__attribute__((noinline)) void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (counting) allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
__attribute__((noinline)) void* operator new[](std::size_t n) { return operator new(n); }
__attribute__((noinline)) void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
// Every delete the plain and nothrow news pair with (the aligned ones stay the library's, pair and all).
__attribute__((noinline)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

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

// A loop that stalls for 100 ms at its 300th period: the watchdog (here allowing 20 missed periods, so
// that the machine's own hiccups do not trip it first) stops the robot then, with the limits respected.
TEST_F(RobotSessionTest, WatchdogStopsTheRobotWhenTheLoopMissesPeriods) {
  struct StallingLoop final : ControlLoop {
    void run(const std::function<bool()>& step) override {
      for (int k = 0; step(); ++k) {
        std::this_thread::sleep_for(std::chrono::microseconds(k == 300 ? 100000 : 100));
      }
    }
  } loop;
  RobotSessionOptions options;
  options.lockstep = false;
  options.wall_clock = true;
  options.watchdog_missed_periods = 20;
  RobotSessionResult r;
  const RobotState end = runSession(EpisodeConfig{}, "attractor", PlannerThreading::kThreaded, options, loop, r);
  EXPECT_EQ(r.outcome, "stopped");
  EXPECT_NE(r.reason.find("watchdog: the loop missed"), std::string::npos) << r.reason;
  EXPECT_GE(r.max_loop_gap_ms, 100.0);
  EXPECT_GE(r.duration_s, 0.3);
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

__attribute__((noinline)) void allocateOnce() {
  std::vector<char> v(64);
  asm volatile("" : : "r"(v.data()) : "memory");  // kept: an unused allocation may be elided
}

// At a tenth of the speed (jerk limits a thousandth) the controlled stop still ends at rest without a
// refusal: its last step to zero stays inside the scaled limits.
TEST_F(RobotSessionTest, TheStopEndsAtRestAtATenthOfTheSpeed) {
  const KinematicChain slow = chain.withLimits(speedScaledLimits(chain.limits(), 0.1));
  const CollisionModel slow_collision = CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), slow);
  EpisodeConfig config;
  config.pipeline = speedScaledPipeline(config.pipeline, 0.1);
  Vec7 away = pandaHome();
  away[0] += 0.3;  // waiting, the MPC takes the arm home: it is moving when the time limit comes
  MockRobot robot(slow, away);
  robot.configure();
  robot.activate();
  const auto names = slow.jointNames();
  VisionStack vision(config.vision, urdf, std::vector<std::string>(names.begin(), names.end()));
  HandoverPipeline pipeline(config.pipeline, methodByName("mpc"), slow, slow_collision, robot, robot, PipelineScene{}, 3,
                            PlannerThreading::kThreadedLockstep);
  RobotSessionOptions options;
  options.time_limit_s = 0.5;
  RobotSession session(config, pipeline, robot, robot, frames, hands, vision, options);
  double fastest = 0;
  MockControlLoop(0.001, false).run([&] {
    const bool go_on = session.step();
    fastest = std::max(fastest, session.lastState().dq.cwiseAbs().maxCoeff());
    return go_on;
  });
  EXPECT_EQ(session.result().outcome, "time_limit") << session.result().reason;
  EXPECT_GT(fastest, 0.005);  // it was moving
  EXPECT_GT(session.result().duration_s, 0.6);  // and braked for a while
  EXPECT_EQ(session.result().rejected_commands, 0);
  RobotState end;
  robot.read(end);
  EXPECT_EQ(end.dq_d.cwiseAbs().maxCoeff(), 0.0);
}

// The 1 kHz step allocates nothing while no perception result or task event arrives: the MPC's plan
// comes from its thread through the slots, commands through the validator (here: the robot waiting for a
// hand, the MPC holding it at home).
TEST_F(RobotSessionTest, TheLoopStepAllocatesNothingBetweenEvents) {
  EpisodeConfig config;
  MockRobot robot(chain, pandaHome());
  robot.configure();
  robot.activate();
  const auto names = chain.jointNames();
  VisionStack vision(config.vision, urdf, std::vector<std::string>(names.begin(), names.end()));
  HandoverPipeline pipeline(config.pipeline, methodByName("mpc"), chain, collision, robot, robot, PipelineScene{}, 3,
                            PlannerThreading::kThreadedLockstep);
  pipeline.reserveComputeTimes(5000);
  RobotSession session(config, pipeline, robot, robot, frames, hands, vision, RobotSessionOptions{});
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(session.step());  // warm-up: first plans, first segmentation requests
  counting = true;
  allocateOnce();  // the counter counts
  counting = false;
  ASSERT_EQ(allocations.exchange(0), 1);
  counting = true;
  for (int k = 0; k < 2000; ++k) session.step();
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_EQ(session.result().outcome, "running");
  EXPECT_EQ(pipeline.task().state(), TaskState::kWait);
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
