// The vision stack on frames it cannot use: no hand, nothing where the hand is, no depth at all, an
// object of three points. No crash, no grasp; fed to the pipeline, the robot keeps waiting.
#include <gtest/gtest.h>

#include "controller/collision/collision_model.h"
#include "controller/common/scenes_dir.h"
#include "controller/pipeline/handover_pipeline.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"
#include "perception/vision/vision_stack.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

// A 160x90 camera beside the robot looking at the handover zone, as the scene's (simplified).
RgbdFrame emptyFrame() {
  RgbdFrame f;
  f.intrinsics = {160, 90, 80, 80, 79.5, 44.5};
  f.T_base_camera.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();  // looking along +y
  f.T_base_camera.translation() = Eigen::Vector3d(0.6, -1.0, 0.3);
  f.rgb.assign(160 * 90 * 3, 0);
  f.depth.assign(160 * 90, 0.0f);
  return f;
}

struct Stack {
  Stack() : urdf(loadUrdfFile(pandaUrdfPath(kScenes))), chain(KinematicChain::fromUrdf(urdf)), vision({}, urdf, names()) {}
  std::vector<std::string> names() const {
    const auto n = KinematicChain::fromUrdf(urdf).jointNames();
    return {n.begin(), n.end()};
  }
  std::vector<GraspCandidate> run(const RgbdFrame& frame, const HandObservation& hand) {
    SegmentedFrame s;
    vision.segment(frame, pandaHome(), 0.08, hand, s);
    return vision.grasps(s);
  }
  UrdfModel urdf;
  KinematicChain chain;
  VisionStack vision;
};

HandObservation handAt(const Eigen::Vector3d& p) {
  HandObservation h;
  h.time = 1;
  h.tracked = true;
  h.p_base_hand = p;
  return h;
}

TEST(VisionStack, FramesWithoutAUsableObjectGiveNoGrasps) {
  Stack stack;
  const Eigen::Vector3d palm(0.6, 0, 0.3);
  // No hand tracked.
  RgbdFrame frame = emptyFrame();
  HandObservation lost = handAt(palm);
  lost.tracked = false;
  EXPECT_TRUE(stack.run(frame, lost).empty());
  // No depth returns at all.
  EXPECT_TRUE(stack.run(frame, handAt(palm)).empty());
  // A wall far behind the hand: returns, but nothing in the hand's region (an empty mask).
  std::fill(frame.depth.begin(), frame.depth.end(), 3.0f);
  std::fill(frame.rgb.begin(), frame.rgb.end(), 120);
  EXPECT_TRUE(stack.run(frame, handAt(palm)).empty());
  // An object of three points beside a skin patch: too few to grasp.
  for (int v = 40; v < 50; ++v)
    for (int u = 70; u < 80; ++u) {  // the hand, at the palm's depth (1.0 m from the camera)
      const int i = frame.index(u, v);
      frame.depth[i] = 1.0f;
      frame.rgb[3 * i] = 219, frame.rgb[3 * i + 1] = 173, frame.rgb[3 * i + 2] = 143;
    }
  for (int u = 80; u < 83; ++u) {
    const int i = frame.index(u, 45);
    frame.depth[i] = 1.0f;
    frame.rgb[3 * i] = 40, frame.rgb[3 * i + 1] = 60, frame.rgb[3 * i + 2] = 200;
  }
  SegmentedFrame s;
  stack.vision.segment(frame, pandaHome(), 0.08, handAt(palm), s);
  EXPECT_GT(s.segmentation.hand_pixels, 50);
  EXPECT_LE(s.segmentation.object_pixels, 3);
  EXPECT_TRUE(stack.vision.grasps(s).empty());
  // A frame of the wrong size.
  RgbdFrame broken = emptyFrame();
  broken.depth.resize(10);
  EXPECT_TRUE(stack.run(broken, handAt(palm)).empty());
}

TEST(VisionStack, WithoutGraspsThePipelineKeepsWaiting) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(kScenes));
  const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain);
  MockRobot robot(chain, pandaHome());
  robot.configure();
  robot.activate();
  HandoverPipeline pipeline({}, methodByName("mpc"), chain, collision, robot, robot, {}, 1);
  for (int k = 0; k < 3000; ++k) {
    RobotState state;
    robot.read(state);
    if (k % 67 == 0) {
      HandObservation hand = handAt(Eigen::Vector3d(0.6, 0, 0.3));
      hand.time = state.time;
      pipeline.onHand(hand);
    }
    if (k % 200 == 0) pipeline.onGrasps(state.time, {});  // what the stack gave
    ASSERT_EQ(pipeline.update(state), ReturnType::kOk);
  }
  EXPECT_EQ(pipeline.task().state(), TaskState::kWait);
  EXPECT_GT(pipeline.task().presentedWithoutGrasp(3.0), 1.0);  // counted toward no_grasp
}

}  // namespace
}  // namespace handover
