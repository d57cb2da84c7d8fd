// The simulated body tracker: the hand is reported with its error model while the depth camera sees it,
// predicted when partly hidden, and lost when something stands between the camera and all of it.
#include <gtest/gtest.h>

#include "controller/kinematics/inverse_kinematics.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/sensors/skeleton_tracker.h"
#include "tests/human_test_fixtures.h"

namespace handover {
namespace {

using testing_support::HandoverRig;
using testing_support::kScenes;
using testing_support::scenario;

// The hand at the handover pose with, optionally, a box `fraction` of the way from the camera to the palm.
struct View {
  View(double fraction, double half_size) {
    const Scenario s = scenario("object: cracker_box\nholding: bottom\nlocation: center\nseed: 4\n");
    SceneConfig config;
    config.scenes_dir = kScenes;
    const Eigen::Vector3d camera = config.camera.position, palm = s.T_world_palm().translation();
    if (fraction > 0) {
      const Eigen::Vector3d c = camera + fraction * (palm - camera);
      config.extra_mjcf.push_back("<mujoco><worldbody><geom name='occluder' type='box' contype='0' conaffinity='0' pos='" +
                                  std::to_string(c.x()) + " " + std::to_string(c.y()) + " " + std::to_string(c.z()) + "' size='" +
                                  std::to_string(half_size) + " " + std::to_string(half_size) + " " + std::to_string(half_size) +
                                  "'/></worldbody></mujoco>");
    }
    world = HandoverWorld::create(s, config);
    world->human().placeAt(world->human().motion().handoverPoseTime());
    RgbdCamera cam(world->world(), "rgbd", 640, 360, {false, false});
    EXPECT_TRUE(cam.capture(frame));
  }
  std::unique_ptr<HandoverWorld> world;
  RgbdFrame frame;
};

TEST(SkeletonTracker, ReportsTheVisibleHandWithItsErrorModel) {
  View v(0, 0);
  SkeletonTrackerConfig config;
  SkeletonTracker tracker(*v.world, config, 7);
  std::vector<Eigen::Vector3d> reports;
  for (int k = 0; k < 200; ++k) {
    const HandObservation o = tracker.observe(k / 15.0, &v.frame);
    ASSERT_TRUE(o.tracked);
    ASSERT_TRUE(o.p_base_wrist && o.p_base_elbow);
    reports.push_back(o.p_base_hand);
  }
  EXPECT_TRUE(tracker.lastVisibility().any());
  // Error = a fixed bias per episode plus jitter: the spread is the jitter's, the offset the bias's.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& r : reports) mean += r / reports.size();
  double spread = 0;
  for (const Eigen::Vector3d& r : reports) spread += (r - mean).squaredNorm() / reports.size();
  spread = std::sqrt(spread / 3);
  const double offset = (mean - tracker.lastTruth()).norm();
  std::printf("palm visible %d: jitter %.4f m per axis, offset %.4f m\n", tracker.lastVisibility().palm, spread, offset);
  EXPECT_LT(spread, tracker.lastVisibility().palm ? 2 * config.jitter : 2 * config.predicted_jitter);
  EXPECT_LT(offset, 4 * config.bias);
  // Same seed, same reports; another seed, others.
  SkeletonTracker one(*v.world, config, 11), same(*v.world, config, 11), other(*v.world, config, 12);
  const Eigen::Vector3d first = one.observe(0, &v.frame).p_base_hand;
  EXPECT_EQ(first, same.observe(0, &v.frame).p_base_hand);
  EXPECT_NE(first, other.observe(0, &v.frame).p_base_hand);
}

TEST(SkeletonTracker, AnOccluderBetweenTheCameraAndTheHandLosesIt) {
  View blocked(0.6, 0.12);  // a 24 cm box 60% of the way: hides palm, wrist and fingertips
  SkeletonTracker tracker(*blocked.world, {}, 1);
  const HandObservation o = tracker.observe(1.0, &blocked.frame);
  EXPECT_FALSE(o.tracked);
  EXPECT_FALSE(tracker.lastVisibility().any());
  // Without a frame to judge by, everything counts as visible.
  EXPECT_TRUE(tracker.observe(1.1, nullptr).tracked);
}

TEST(SkeletonTracker, APartlyHiddenHandIsStillTracked) {
  View partly(0.9, 0.015);  // a 3 cm cube just in front of the palm
  SkeletonTracker tracker(*partly.world, {}, 1);
  const HandObservation o = tracker.observe(1.0, &partly.frame);
  EXPECT_TRUE(o.tracked);
  EXPECT_FALSE(tracker.lastVisibility().palm);
  EXPECT_TRUE(tracker.lastVisibility().wrist || tracker.lastVisibility().tip);
  EXPECT_LT((o.p_base_hand - tracker.lastTruth()).norm(), 0.06);
}

// The robot's own arm as the occluder: the gripper posed on the camera's line of sight to the palm,
// `fraction` of the way, its fingers toward the hand (as when it reaches in front of the camera);
// fraction 0: the arm at home.
bool trackedWithGripperOnTheLine(double fraction, bool* ik_ok) {
  HandoverRig rig(scenario("object: banana\nholding: middle\nlocation: center\nseed: 4\n"));
  rig.handover->human().placeAt(rig.handover->human().motion().handoverPoseTime());
  RgbdCamera camera(rig.world(), "rgbd", 640, 360, {false, false});
  RgbdFrame frame;
  EXPECT_TRUE(camera.capture(frame));  // where the camera is, in the robot base frame
  const Eigen::Vector3d eye = frame.T_base_camera.translation(), palm = rig.handover->human().palmPose().translation();
  const Eigen::Vector3d z = (palm - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Pose target = Pose::Identity();
  target.linear() << x, z.cross(x), z;
  target.translation() = eye + fraction * (palm - eye);
  const IkResult ik = fraction > 0 ? solveIk(rig.chain, target, pandaHome()) : IkResult{pandaHome(), true};
  *ik_ok = ik.converged;
  const mjModel* m = rig.world().model();
  const auto names = rig.chain.jointNames();
  for (int i = 0; i < kDof; ++i) rig.world().data()->qpos[m->jnt_qposadr[rig.world().id(mjOBJ_JOINT, names[i])]] = ik.q[i];
  rig.world().forward();
  EXPECT_TRUE(camera.capture(frame));
  SkeletonTracker tracker(*rig.handover, {}, 1);
  const bool tracked = tracker.observe(1.0, &frame).tracked;
  const SkeletonVisibility& v = tracker.lastVisibility();
  std::printf("gripper %.2f of the way: palm %d wrist %d tip %d\n", fraction, v.palm, v.wrist, v.tip);
  return tracked;
}

TEST(SkeletonTracker, TheRobotsArmInFrontOfTheHandCausesADropout) {
  bool ik_ok = false;
  EXPECT_TRUE(trackedWithGripperOnTheLine(0, &ik_ok));  // the arm at home: the same hand is seen
  EXPECT_FALSE(trackedWithGripperOnTheLine(0.7, &ik_ok));
  EXPECT_TRUE(ik_ok);
}

}  // namespace
}  // namespace handover
