// HandoverPipeline on the mock robot, no simulator: perception in, joint commands and gripper actions out
// through the robot's interfaces, with each method's motion and grasp selection wired as named.
#include <gtest/gtest.h>

#include "controller/collision/collision_model.h"
#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/learned/learned_reachability.h"
#include "controller/pipeline/handover_pipeline.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"
#include "controller/task/ik_reachability.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

// A top-down grasp in front of the robot (TCP z down).
GraspCandidate topGrasp(const Eigen::Vector3d& p, int id) {
  GraspCandidate g;
  g.T_base_grasp.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  g.T_base_grasp.translation() = p;
  g.score = 0.9;
  g.id = id;
  return g;
}

struct Rig {
  explicit Rig(const std::string& method, PipelineConfig config = {})
      : chain(KinematicChain::fromUrdfFile(pandaUrdfPath(kScenes))),
        collision(CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain)),
        robot(chain, pandaHome()) {
    robot.configure();
    robot.activate();
    PipelineScene scene;
    scene.table = BoxObstacle{Eigen::Vector3d(0.5, 0, -0.02), Eigen::Vector3d(0.6, 0.8, 0.02)};
    scene.camera = Eigen::Vector3d(0.1, -1.1, 0.9);
    pipeline = std::make_unique<HandoverPipeline>(config, methodByName(method), chain, collision, robot, robot, scene, 7);
  }
  // The hand observed at 15 Hz and the grasps at 5 Hz, as perception would report them, at 1 kHz.
  template <typename Until>
  bool run(double seconds, Until until) {
    for (int k = 0; k * robot.period() < seconds; ++k, ++tick) {
      RobotState state;
      robot.read(state);
      if (tick % 67 == 0) pipeline->onHand({state.time, true, hand});
      if (tick % 200 == 0) pipeline->onGrasps(state.time, grasps);
      if (pipeline->update(state) != ReturnType::kOk) ++refused;
      if (until()) return true;
    }
    return false;
  }

  KinematicChain chain;
  CollisionModel collision;
  MockRobot robot;
  std::unique_ptr<HandoverPipeline> pipeline;
  Eigen::Vector3d hand{0.62, 0.0, 0.28};
  std::vector<GraspCandidate> grasps;
  long tick = 0;
  int refused = 0;
};

class EveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethod, ApproachesThePresentedGraspsStandoffThroughTheRobotInterface) {
  Rig rig(GetParam());
  rig.grasps = {topGrasp({0.55, 0.0, 0.30}, 1)};
  const bool reached = rig.run(8.0, [&] { return rig.pipeline->task().state() == TaskState::kGraspForward; });
  EXPECT_TRUE(reached) << GetParam() << " in state " << taskStateName(rig.pipeline->task().state());
  EXPECT_EQ(rig.refused, 0);
  EXPECT_EQ(rig.pipeline->task().graspAttempts(), 1);
  // The method's own motion did it.
  const auto& compute = rig.pipeline->computeTimes();
  const Method& m = methodByName(GetParam());
  const std::string own = std::string("motion_") + motionName(m.motion);
  for (const std::string key : {"motion_mpc", "motion_rmpflow", "motion_attractor"})
    EXPECT_EQ(compute.count(key), key == own ? 1u : 0u) << key;
  EXPECT_GT(compute.at("task").size(), 100u);
  EXPECT_GT(compute.at("grasp_selection").size(), 1u);
}

// A refused command (here one injected into the robot interface mid-approach) costs one period: the
// policy resumes from where the robot holds still, instead of commanding on from the refused motion.
TEST_P(EveryMethod, AfterARefusedCommandThePolicyResumesFromRest) {
  Rig rig(GetParam());
  rig.grasps = {topGrasp({0.55, 0.0, 0.30}, 1)};
  rig.run(8.0, [&] { return rig.pipeline->task().state() == TaskState::kApproach && rig.robot.period() * rig.tick > 1.0; });
  rig.run(0.3, [] { return false; });  // moving toward the standoff
  RobotState state;
  rig.robot.read(state);
  ASSERT_GT(state.dq_d.norm(), 0.01) << "not moving";
  JointVelocities bad;
  bad.dq = state.dq_d + Vec7::Constant(1.0);  // an acceleration of 1000 rad/s^2
  ASSERT_NE(rig.robot.write(bad), ReturnType::kOk);
  rig.run(2.0, [] { return false; });
  EXPECT_EQ(rig.refused, 0) << GetParam();
}

TEST_P(EveryMethod, ReachabilityFiltersGraspsOnlyForTheRMethods) {
  // The only grasp is 1.5 m away: the -R methods cannot select it and keep waiting; the others go, and the
  // MPC's branch guide, finding no configuration that reaches it, makes the task give it up at once.
  Rig rig(GetParam());
  rig.grasps = {topGrasp({1.5, 0.0, 0.30}, 3)};
  rig.run(1.5, [] { return false; });
  const Method& m = methodByName(GetParam());
  const TaskStateMachine& task = rig.pipeline->task();
  EXPECT_EQ(task.state(), m.reachability ? TaskState::kWait : TaskState::kApproach) << GetParam();
  const bool given_up = task.log().find("gives up on grasp 3: no configuration reaches it") != std::string::npos;
  EXPECT_EQ(given_up, m.motion == Motion::mpc && !m.reachability) << task.log();
  EXPECT_EQ(task.presentedWithoutGrasp(rig.tick * 0.001) > 0, m.reachability || m.motion == Motion::mpc) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod,
                         ::testing::Values("mpc", "mpc-r", "mpc-goalset", "yang2021", "yang2021-r", "attractor", "attractor-r"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

// As the paper's -R variants: the learned model unless IK is configured; none without -R.
TEST(HandoverPipeline, TheRMethodsSelectWithTheLearnedReachabilityUnlessIkIsConfigured) {
  EXPECT_NE(dynamic_cast<const LearnedReachability*>(Rig("mpc-r").pipeline->reachability()), nullptr);
  EXPECT_NE(dynamic_cast<const LearnedReachability*>(Rig("yang2021-r").pipeline->reachability()), nullptr);
  PipelineConfig ik;
  ik.selection.reachability = "ik";
  EXPECT_NE(dynamic_cast<const IkReachability*>(Rig("mpc-r", ik).pipeline->reachability()), nullptr);
  EXPECT_EQ(Rig("mpc").pipeline->reachability(), nullptr);
  EXPECT_EQ(Rig("yang2021").pipeline->reachability(), nullptr);
}

TEST(HandoverPipeline, TheGoalSetMethodAsksForEveryDistinctGraspInBothFlips) {
  Rig goal_set("mpc-goalset"), single("mpc");
  for (Rig* rig : {&goal_set, &single}) {
    rig->grasps = {topGrasp({0.55, 0.0, 0.30}, 1), topGrasp({0.55, 0.1, 0.30}, 2), topGrasp({0.55, 0.12, 0.30}, 3)};
    rig->run(1.0, [&] { return rig->pipeline->task().state() == TaskState::kApproach; });
    ASSERT_EQ(rig->pipeline->task().state(), TaskState::kApproach);
    rig->run(0.01, [] { return false; });
  }
  // Grasps 2 and 3 are 2 cm apart (under goal_set_separation): one of them is kept.
  EXPECT_EQ(goal_set.pipeline->lastRequest().tcp_goals.size(), 4u);
  EXPECT_EQ(single.pipeline->lastRequest().tcp_goals.size(), 2u);
}

TEST(HandoverPipeline, TheTrackedHandBecomesTheObstacleSphere) {
  PipelineConfig config;
  config.hand.palm_radius = 0.09;
  Rig rig("yang2021", config);
  EXPECT_FALSE(rig.pipeline->obstacles().hand);
  EXPECT_TRUE(rig.pipeline->obstacles().table);
  rig.pipeline->onHand({0.0, true, Eigen::Vector3d(0.6, 0.1, 0.3)});
  ASSERT_TRUE(rig.pipeline->obstacles().hand);
  EXPECT_EQ(rig.pipeline->obstacles().hand->centre, Eigen::Vector3d(0.6, 0.1, 0.3));
  EXPECT_EQ(rig.pipeline->obstacles().hand->radius, 0.09);
  // Lost by the tracker, or an older estimate arriving late: the sphere stays where the hand was seen.
  rig.pipeline->onHand({0.1, false, Eigen::Vector3d::Zero()});
  rig.pipeline->onHand({-0.5, true, Eigen::Vector3d(0.3, 0.3, 0.3)});
  EXPECT_EQ(rig.pipeline->obstacles().hand->centre, Eigen::Vector3d(0.6, 0.1, 0.3));
  rig.pipeline->onHand({0.2, true, Eigen::Vector3d(0.61, 0.1, 0.3)});
  EXPECT_EQ(rig.pipeline->obstacles().hand->centre, Eigen::Vector3d(0.61, 0.1, 0.3));
  EXPECT_EQ(rig.pipeline->obstacles().hand->num_capsules, 0);  // no joints reported: the sphere alone
}

TEST(HandoverPipeline, TheTrackedJointsAddCapsulesOverTheFingersThumbAndForearm) {
  PipelineConfig config;
  config.hand.thumb_radius = 0;  // left out
  Rig rig("mpc", config);
  HandObservation o{0.0, true, Eigen::Vector3d(0.6, 0.0, 0.3)};
  o.p_base_handtip = Eigen::Vector3d(0.6, 0.0, 0.45);
  o.p_base_thumb = Eigen::Vector3d(0.6, -0.06, 0.33);
  o.p_base_wrist = Eigen::Vector3d(0.6, 0.0, 0.25);
  o.p_base_elbow = Eigen::Vector3d(0.85, 0.0, 0.2);
  rig.pipeline->onHand(o);
  const HandObstacle& h = *rig.pipeline->obstacles().hand;
  ASSERT_EQ(h.num_capsules, 2);
  EXPECT_EQ(h.capsules[0].b, *o.p_base_handtip);
  EXPECT_EQ(h.capsules[0].radius, 0.03);
  EXPECT_EQ(h.capsules[1].a, *o.p_base_wrist);
  // A point beside the fingertips, outside the palm sphere: the fingers' capsule is nearest.
  const HandDistance d = handDistance(h, Eigen::Vector3d(0.65, 0.0, 0.44));
  EXPECT_NEAR(d.distance, 0.05 - 0.03, 1e-12);
  EXPECT_NEAR(d.away.x(), 1.0, 1e-12);
  // Beside the forearm's middle.
  EXPECT_NEAR(signedDistance(h, Eigen::Vector3d(0.725, 0.1, 0.225)), 0.1 - 0.045, 1e-12);
}

TEST(HandoverPipeline, AnUnreachablePlacePoseIsRefusedAtConstruction) {
  PipelineConfig config;
  config.task.place_position = Eigen::Vector3d(1.6, 0, 0.3);
  try {
    Rig rig("mpc", config);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "place_position");
  }
}

}  // namespace
}  // namespace handover
