// Hand and object segmentation on rendered frames, measured against the renderer's own geom ids; frames
// without a hand, without depth or of the wrong size give empty masks and no crash.
#include <gtest/gtest.h>

#include "controller/kinematics/inverse_kinematics.h"
#include "perception/vision/hand_object_segmenter.h"
#include "sim/mujoco/ground_truth_masks.h"
#include "sim/mujoco/rgbd_camera.h"
#include "tests/human_test_fixtures.h"

namespace handover {
namespace {

using testing_support::HandoverRig;
using testing_support::kScenes;
using testing_support::scenario;

struct Scene {
  explicit Scene(const std::string& yaml, const Vec7& q = pandaHome())
      : rig(scenario(yaml)), urdf(loadUrdfFile(pandaUrdfPath(kScenes))), robot_model(urdf, jointNames()) {
    rig.handover->human().placeAt(rig.handover->human().motion().handoverPoseTime());
    robot_q = q;
    RgbdCamera camera(rig.world(), "rgbd", 640, 360);
    // The arm posed as asked (kinematically: only the picture matters here).
    const mjModel* m = rig.world().model();
    for (int i = 0; i < kDof; ++i)
      rig.world().data()->qpos[m->jnt_qposadr[rig.world().id(mjOBJ_JOINT, jointNames()[i])]] = q[i];
    rig.world().forward();
    EXPECT_TRUE(camera.capture(frame));
    robot_model.pose(q, rig.robot->gripperWidth());
    hand.time = frame.time;
    hand.tracked = true;
    const Pose palm = rig.handover->human().palmPose();
    hand.p_base_hand = palm.translation();
    const HandModel& model = rig.handover->scenario().hand;
    const Eigen::Vector3d& h = model.palm_half_extents;
    hand.p_base_wrist = palm * Eigen::Vector3d(-h.x(), 0, -h.z());
    hand.p_base_elbow = palm * Eigen::Vector3d(-h.x() - model.forearm_length, 0, -h.z());
    truth = groundTruthMasks(rig.world(), frame);
  }
  std::vector<std::string> jointNames() const {
    const auto n = rig.chain.jointNames();
    return {n.begin(), n.end()};
  }
  HandoverRig rig;
  UrdfModel urdf;
  RobotBodyModel robot_model;
  Vec7 robot_q;
  RgbdFrame frame;
  HandObservation hand;
  GroundTruthMasks truth;
};

TEST(HandObjectSegmenter, MasksMatchTheRenderersAtTheHandoverPose) {
  for (const char* yaml : {"object: pepper_bottle\nholding: lying\nlocation: left\n", "object: mug\nlocation: right\n",
                           "object: banana\nholding: middle\nlocation: center\n"}) {
    Scene s(yaml);
    Segmentation seg;
    HandObjectSegmenter segmenter;
    segmenter.segment(s.frame, s.hand, s.robot_model, seg);
    const double hand_iou = maskIou(seg.hand_mask, s.truth.hand), object_iou = maskIou(seg.object_mask, s.truth.object);
    std::printf("%s  IoU hand %.3f object %.3f (%d / %d object pixels)\n", yaml, hand_iou, object_iou, seg.object_pixels,
                s.truth.object_pixels);
    EXPECT_GT(hand_iou, 0.9);
    EXPECT_GT(object_iou, 0.85);
    EXPECT_EQ(static_cast<int>(seg.object_points.points.size()), seg.object_pixels);
  }
}

TEST(HandObjectSegmenter, TheRobotBesideTheHandIsNeitherHandNorObject) {
  // The gripper reached out next to the object, as during the approach.
  Scene s("object: cracker_box\nholding: bottom\nlocation: center\n");
  Pose near = s.rig.handover->human().palmPose();
  near.translation() += Eigen::Vector3d(-0.16, -0.05, 0.12);
  near.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const IkResult ik = solveIk(s.rig.chain, near, pandaHome());
  ASSERT_TRUE(ik.converged);
  Scene with_robot("object: cracker_box\nholding: bottom\nlocation: center\n", ik.q);
  Segmentation seg;
  HandObjectSegmenter().segment(with_robot.frame, with_robot.hand, with_robot.robot_model, seg);
  const mjModel* m = with_robot.rig.world().model();
  int robot_labelled = 0, robot_near = 0;
  for (size_t i = 0; i < seg.hand_mask.size(); ++i) {
    const int g = with_robot.frame.segmentation[i];
    const char* body = g >= 0 ? mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]) : nullptr;
    if (!body || std::string(body).rfind("panda_", 0) != 0) continue;
    ++robot_near;
    robot_labelled += seg.hand_mask[i] || seg.object_mask[i];
  }
  std::printf("robot pixels %d, labelled hand or object %d; IoU hand %.3f object %.3f\n", robot_near, robot_labelled,
              maskIou(seg.hand_mask, with_robot.truth.hand), maskIou(seg.object_mask, with_robot.truth.object));
  EXPECT_GT(robot_near, 1000);
  EXPECT_LT(robot_labelled, robot_near / 100);
  EXPECT_GT(maskIou(seg.object_mask, with_robot.truth.object), 0.85);
}

TEST(HandObjectSegmenter, BadFramesGiveEmptyMasks) {
  Scene s("object: cracker_box\nholding: side\nlocation: center\n");
  HandObjectSegmenter segmenter;
  Segmentation seg;
  HandObservation lost = s.hand;
  lost.tracked = false;
  segmenter.segment(s.frame, lost, s.robot_model, seg);  // no hand
  EXPECT_EQ(seg.hand_pixels + seg.object_pixels, 0);
  EXPECT_EQ(seg.hand_mask.size(), s.frame.depth.size());
  RgbdFrame no_depth = s.frame;
  std::fill(no_depth.depth.begin(), no_depth.depth.end(), 0.0f);  // no returns at all
  segmenter.segment(no_depth, s.hand, s.robot_model, seg);
  EXPECT_EQ(seg.hand_pixels + seg.object_pixels, 0);
  RgbdFrame broken = s.frame;
  broken.rgb.resize(10);  // wrong size
  segmenter.segment(broken, s.hand, s.robot_model, seg);
  EXPECT_EQ(seg.hand_pixels + seg.object_pixels, 0);
  HandObservation behind = s.hand;
  behind.p_base_hand = s.frame.T_base_camera * Eigen::Vector3d(0, 0, -1);  // behind the camera
  segmenter.segment(s.frame, behind, s.robot_model, seg);
  EXPECT_EQ(seg.hand_pixels + seg.object_pixels, 0);
}

}  // namespace
}  // namespace handover
