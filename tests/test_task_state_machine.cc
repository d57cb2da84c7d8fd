// The task state machine on the mock robot with the reactive policy: Wait until a still hand with
// grasps is in the workspace, Approach the standoff, the blocking Grasp (early close on contact, missed
// grasps retried), Drop and home.
#include <gtest/gtest.h>

#include "controller/motion/reactive_policy.h"
#include "controller/kinematics/inverse_kinematics.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"
#include "controller/common/input_error.h"
#include "controller/task/task_state_machine.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

// A pointing-down grasp in front of the robot, and a rig that runs the loop at 1 kHz.
GraspCandidate graspAt(const Eigen::Vector3d& p) {
  GraspCandidate g;
  g.T_base_grasp.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  g.T_base_grasp.translation() = p;
  g.score = 0.9;
  g.id = 7;
  return g;
}

struct Rig {
  Rig()
      : chain(KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf")),
        robot(chain, pandaHome()),
        selector({}, nullptr, chain.tipPose(pandaHome())),
        policy(chain, {}, pandaHome(), robot.period()) {
    Pose place = Pose::Identity();
    place.linear() = graspAt({0, 0, 0}).T_base_grasp.linear();
    place.translation() = config.place_position;
    q_place = solveIk(chain, place, pandaHome()).q;
    fsm = std::make_unique<TaskStateMachine>(config, selector, contact, robot, pandaHome(), q_place);
    robot.configure();
    robot.activate();
    robot.read(state);
    policy.reset(state);
  }
  // Runs until `until` says stop or `seconds` pass; the hand is observed at 15 Hz, grasps at 5 Hz.
  template <typename Until>
  void run(double seconds, Until until) {
    for (int k = 0; k * robot.period() < seconds; ++k, ++tick) {
      robot.read(state);
      state.O_F_ext_hat_K.head<3>() = external_force;
      if (tick % 67 == 0 && hand) fsm->onHand({state.time, !lost, *hand});
      if (tick % 200 == 0) fsm->onGrasps(state.time, grasps);
      const MotionRequest m = fsm->update(state);
      last_request = m;
      ASSERT_EQ(robot.write(policy.update(state, m, {})), ReturnType::kOk) << robot.lastError();
      if (until()) return;
    }
  }

  TaskConfig config;
  KinematicChain chain;
  MockRobot robot;
  GraspSelector selector;
  ForceThresholdContact contact;
  ReactivePolicy policy;
  Vec7 q_place;
  std::unique_ptr<TaskStateMachine> fsm;
  RobotState state;
  long tick = 0;
  std::optional<Eigen::Vector3d> hand;
  bool lost = false;  // the tracker reports the hand as not tracked
  std::vector<GraspCandidate> grasps;
  Eigen::Vector3d external_force = Eigen::Vector3d::Zero();
  MotionRequest last_request;
};

TEST(TaskStateMachine, WaitsForAStillHandWithGraspsInTheWorkspace) {
  Rig rig;
  rig.run(1.0, [] { return false; });
  EXPECT_EQ(rig.fsm->state(), TaskState::kWait) << "no hand";
  rig.hand = Eigen::Vector3d(1.2, 0, 0.3);  // outside the workspace
  rig.grasps = {graspAt({0.55, 0, 0.3})};
  rig.run(1.0, [] { return false; });
  EXPECT_EQ(rig.fsm->state(), TaskState::kWait) << "hand outside the workspace";
  rig.hand = Eigen::Vector3d(0.6, 0, 0.3);
  rig.grasps.clear();
  rig.run(1.0, [] { return false; });
  EXPECT_EQ(rig.fsm->state(), TaskState::kWait) << "no grasps";
  EXPECT_GT(rig.fsm->presentedWithoutGrasp(rig.state.time), 0.4);
  rig.grasps = {graspAt({0.55, 0, 0.3})};
  rig.run(1.0, [&] { return rig.fsm->state() != TaskState::kWait; });
  EXPECT_EQ(rig.fsm->state(), TaskState::kApproach);
  EXPECT_GT(rig.fsm->times().approach_started, 2.99) << "only once grasps came";
}

TEST(TaskStateMachine, HandsOverFromApproachThroughGraspAndDropToHome) {
  Rig rig;
  rig.robot.setObjectWidth(0.05);
  rig.hand = Eigen::Vector3d(0.6, 0.05, 0.22);
  const GraspCandidate g = graspAt({0.55, 0.05, 0.30});
  rig.grasps = {g};
  double grasp_done = -1, retreat = -1;  // the gripper's grasp ending; the retreat starting
  rig.run(30, [&] {
    if (rig.fsm->state() == TaskState::kGraspClose && grasp_done < 0 && !rig.robot.readOnce().busy) grasp_done = rig.state.time;
    if (rig.fsm->state() == TaskState::kGraspRetreat && retreat < 0) retreat = rig.state.time;
    return rig.fsm->state() == TaskState::kDone;
  });
  ASSERT_EQ(rig.fsm->state(), TaskState::kDone) << rig.fsm->log();
  // Held still after the grasp ends, for the human to let go (0.1 s after both fingers touch).
  EXPECT_NEAR(retreat - grasp_done, rig.config.hold_after_close_s, 0.0025);  // two ticks of sampling
  const TaskTimes& t = rig.fsm->times();
  EXPECT_LT(t.approach_started, t.standoff_reached);
  EXPECT_LT(t.standoff_reached, t.closing_started);
  EXPECT_LT(t.closing_started, t.retreat_done);
  EXPECT_LT(t.retreat_done, t.placed);
  EXPECT_LT(t.placed, t.done);
  EXPECT_EQ(rig.fsm->graspAttempts(), 1);
  EXPECT_LT((rig.state.q - pandaHome()).cwiseAbs().maxCoeff(), rig.config.joint_goal_tolerance);
  std::printf("%s", rig.fsm->log().c_str());
}

// Holding the object low (a grasp from 45 degrees above, 0.08 m over the table), the robot lifts it straight up to
// lift_to_z before heading for the place pose, and asks the motion to keep the held object off the table.
TEST(TaskStateMachine, ALowGraspIsLiftedStraightUpBeforeThePlacePose) {
  Rig rig;
  rig.robot.setObjectWidth(0.05);
  rig.hand = Eigen::Vector3d(0.62, 0.0, 0.26);
  GraspCandidate g = graspAt({0.55, 0.0, 0.08});
  g.T_base_grasp.linear() = Eigen::AngleAxisd(0.75 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();  // z forward, down
  rig.grasps = {g};
  double lift_started = -1, min_z = 1, max_xy_drift = 0;
  Eigen::Vector3d lift_start = Eigen::Vector3d::Zero();
  double held_radius = -1;
  rig.run(30, [&] {
    const TaskState s = rig.fsm->state();
    const Eigen::Vector3d p = rig.state.O_T_EE.translation();
    if (s == TaskState::kDropLift) {
      if (lift_started < 0) lift_started = rig.state.time, lift_start = p;
      min_z = std::min(min_z, p.z());
      max_xy_drift = std::max(max_xy_drift, (p - lift_start).head<2>().norm());
    }
    if (s == TaskState::kDropToPlace && held_radius < 0) held_radius = rig.last_request.held_radius;
    return s == TaskState::kDropToPlace && rig.state.O_T_EE.translation().z() > rig.config.lift_to_z + 0.02;
  });
  ASSERT_GT(lift_started, 0) << rig.fsm->log() << " at " << rig.state.time;
  EXPECT_LT(lift_start.z(), 0.2);
  EXPECT_GT(min_z, lift_start.z() - 0.005);  // never lower than where it started
  EXPECT_LT(max_xy_drift, 0.01);              // straight up
  EXPECT_NE(rig.fsm->log().find("drop_lift"), std::string::npos);
  EXPECT_EQ(held_radius, rig.config.held_clearance);
}

TEST(TaskStateMachine, ClosesAtTheGraspPoseAndRetriesAMissedGrasp) {
  Rig rig;
  rig.robot.setObjectWidth(-1);  // nothing between the fingers: they close fully
  rig.hand = Eigen::Vector3d(0.6, 0.05, 0.22);
  const GraspCandidate g = graspAt({0.55, 0.05, 0.30});
  rig.grasps = {g};
  Pose at_close = Pose::Identity();
  rig.run(20, [&] {
    if (rig.fsm->state() == TaskState::kGraspClose && at_close.translation().isZero()) at_close = rig.state.O_T_EE;
    return rig.fsm->graspAttempts() == 2;
  });
  EXPECT_EQ(rig.fsm->graspAttempts(), 2) << rig.fsm->log();
  EXPECT_LT((at_close.translation() - g.T_base_grasp.translation()).norm(), rig.config.grasp_position + 0.002);
  EXPECT_NE(rig.fsm->log().find("grasp_retreat"), std::string::npos);
  EXPECT_EQ(rig.fsm->state(), TaskState::kGraspForward) << "after a miss it approached and went in again";
}

TEST(TaskStateMachine, ContactClosesTheGripperEarly) {
  Rig rig;
  rig.robot.setObjectWidth(0.05);
  rig.hand = Eigen::Vector3d(0.6, 0.05, 0.22);
  const GraspCandidate g = graspAt({0.55, 0.05, 0.30});
  rig.grasps = {g};
  rig.run(20, [&] { return rig.fsm->state() == TaskState::kGraspForward; });
  ASSERT_EQ(rig.fsm->state(), TaskState::kGraspForward);
  rig.run(0.3, [] { return false; });  // on the way in
  EXPECT_EQ(rig.fsm->state(), TaskState::kGraspForward);
  rig.external_force = Eigen::Vector3d(0, 0, 8);  // the human pushes the object into the hand
  rig.run(0.1, [&] { return rig.fsm->state() == TaskState::kGraspClose; });
  EXPECT_EQ(rig.fsm->state(), TaskState::kGraspClose);
  EXPECT_GT((rig.state.O_T_EE.translation() - g.T_base_grasp.translation()).norm(), 0.05) << "closed before the grasp pose";
}

// A grasp at the edge of the arm's reach: the standoff is reachable, the grasp is not, and the line stalls
// short of it with nothing touched. Closing there would grab at whatever is beside the gripper (the
// human's fingers, measured in a vision episode); with stall_back_out_m the arm backs out with the gripper
// open and passes that grasp over.
TEST(TaskStateMachine, ALineThatStallsFarShortOfTheGraspBacksOutWithoutClosing) {
  for (const double back_out : {0.0, 0.03}) {
    Rig rig;
    rig.config.stall_back_out_m = back_out;
    rig.fsm = std::make_unique<TaskStateMachine>(rig.config, rig.selector, rig.contact, rig.robot, pandaHome(), rig.q_place);
    rig.robot.setObjectWidth(-1);
    rig.hand = Eigen::Vector3d(0.75, 0.0, 0.35);
    GraspCandidate g = graspAt({0.98, 0.0, 0.40});
    g.T_base_grasp.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // approach along +x
    rig.grasps = {g};
    double closest = 1e9;
    bool closed = false;
    rig.run(20, [&] {
      if (rig.fsm->state() == TaskState::kGraspForward)
        closest = std::min(closest, (rig.state.O_T_EE.translation() - g.T_base_grasp.translation()).norm());
      closed = closed || rig.fsm->state() == TaskState::kGraspClose;
      return rig.fsm->graspAttempts() == 1 && rig.fsm->state() == TaskState::kApproach;
    });
    ASSERT_EQ(rig.fsm->graspAttempts(), 1) << rig.fsm->log();
    EXPECT_GT(closest, 0.03) << "the line cannot reach this grasp";
    if (back_out > 0) {
      EXPECT_FALSE(closed) << rig.fsm->log();
      EXPECT_NE(rig.fsm->log().find("cm short of grasp 7: backs out"), std::string::npos) << rig.fsm->log();
      EXPECT_EQ(rig.fsm->state(), TaskState::kApproach);
      EXPECT_GT(rig.robot.readOnce().width, 0.07) << "the gripper stayed open";
      rig.run(0.3, [] { return false; });
      EXPECT_FALSE(rig.fsm->target().has_value()) << "that grasp is passed over (avoid_grasp_s)";
    } else {
      EXPECT_TRUE(closed);
      EXPECT_NE(rig.fsm->log().find("closes: line stalled"), std::string::npos) << rig.fsm->log();
    }
    std::printf("stall_back_out_m %.2f: line stopped %.1f cm short\n%s", back_out, 100 * closest, rig.fsm->log().c_str());
  }
}

TEST(TaskStateMachine, GoesBackToWaitWhenTheHandLeaves) {
  Rig rig;
  rig.hand = Eigen::Vector3d(0.6, 0.05, 0.22);
  rig.grasps = {graspAt({0.55, 0.05, 0.30})};
  rig.run(5, [&] { return rig.fsm->state() == TaskState::kApproach; });
  ASSERT_EQ(rig.fsm->state(), TaskState::kApproach);
  rig.hand = Eigen::Vector3d(1.2, -0.2, 0.3);
  rig.run(0.5, [&] { return rig.fsm->state() == TaskState::kWait; });
  EXPECT_EQ(rig.fsm->state(), TaskState::kWait);
}

// A dropout (the arm hides the hand for a few frames) keeps the approach; a hand lost for longer than
// hand_lost_s sends the robot back to Wait.
TEST(TaskStateMachine, ABriefDropoutKeepsTheApproachALongOneWaits) {
  Rig rig;
  rig.hand = Eigen::Vector3d(0.6, 0.05, 0.22);
  rig.grasps = {graspAt({0.55, 0.05, 0.30})};
  rig.run(5, [&] { return rig.fsm->state() == TaskState::kApproach; });
  ASSERT_EQ(rig.fsm->state(), TaskState::kApproach);
  rig.lost = true;
  rig.run(0.3, [&] { return rig.fsm->state() != TaskState::kApproach; });  // 4-5 lost frames
  EXPECT_EQ(rig.fsm->state(), TaskState::kApproach);
  rig.run(0.5, [&] { return rig.fsm->state() == TaskState::kWait; });
  EXPECT_EQ(rig.fsm->state(), TaskState::kWait);
}

// The selected grasp seen again: within the noise it is averaged with its estimate; carried farther by
// the hand, it is taken as seen, so the estimate does not trail a moving object.
TEST(TaskStateMachine, TheSelectedGraspIsSmoothedWithinTheNoiseAndFollowedBeyondIt) {
  Rig rig;
  rig.robot.read(rig.state);
  rig.fsm->onGrasps(0.0, {graspAt({0.55, 0.0, 0.30})});
  rig.fsm->onGrasps(0.2, {graspAt({0.55, 0.004, 0.30})});  // 4 mm: noise
  ASSERT_TRUE(rig.fsm->target());
  EXPECT_NEAR(rig.fsm->target()->T_base_grasp.translation().y(), 0.3 * 0.004, 1e-9);
  rig.fsm->onGrasps(0.4, {graspAt({0.50, 0.03, 0.30})});  // 6 cm: the hand moved it
  EXPECT_NEAR((rig.fsm->target()->T_base_grasp.translation() - Eigen::Vector3d(0.50, 0.03, 0.30)).norm(), 0, 1e-9);
}

TEST(TaskStateMachine, GivesUpOnAGraspItCannotApproachAndTakesAnother) {
  Rig rig;
  rig.hand = Eigen::Vector3d(0.6, 0.05, 0.22);
  GraspCandidate far = graspAt({1.5, 0.0, 0.3});  // beyond the arm: the approach stalls
  far.id = 1;
  far.score = 1.0;
  GraspCandidate near = graspAt({0.55, 0.05, 0.30});
  near.id = 2;
  near.score = 0.1;  // below the selection's minimum score: chosen only once the other is given up
  rig.grasps = {far, near};
  rig.run(15, [&] { return rig.fsm->state() == TaskState::kGraspForward; });
  ASSERT_EQ(rig.fsm->state(), TaskState::kGraspForward) << rig.fsm->log();
  EXPECT_EQ(rig.fsm->target()->id, 2);
  EXPECT_NE(rig.fsm->log().find("gives up on grasp 1"), std::string::npos) << rig.fsm->log();
}

TEST(TaskStateMachine, ConfigErrorsNameTheKey) {
  TaskConfig c;
  EXPECT_THROW(loadConfig(YamlReader::fromString("standoff_m: 2\n", "task.yaml"), c), InputError);
  EXPECT_THROW(loadConfig(YamlReader::fromString("standof_m: 0.1\n", "task.yaml"), c), InputError);
  EXPECT_THROW(loadConfig(YamlReader::fromString("workspace_min: [1, 1, 1]\nworkspace_max: [0, 0, 0]\n", "task.yaml"), c), InputError);
  TaskConfig fresh;
  loadConfig(YamlReader::fromString("standoff_m: 0.12\n", "task.yaml"), fresh);
  EXPECT_EQ(fresh.standoff_m, 0.12);
}

}  // namespace
}  // namespace handover
