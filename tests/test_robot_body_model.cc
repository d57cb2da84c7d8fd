// RobotBodyModel: the robot's shape from its URDF alone matches what the simulator draws of it, in any
// joint state and gripper width (so the segmentation can remove the robot's pixels).
#include <gtest/gtest.h>

#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/kinematics/kinematic_chain.h"
#include "controller/robot/panda_constants.h"
#include "perception/point_cloud.h"
#include "perception/vision/robot_body_model.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mujoco/sim_robot.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

TEST(RobotBodyModel, EveryRenderedRobotPixelLiesOnTheModelsSurface) {
  const UrdfModel urdf = loadUrdfFile(pandaUrdfPath(kScenes));
  const KinematicChain chain = KinematicChain::fromUrdf(urdf);
  const auto names = chain.jointNames();
  RobotBodyModel model(urdf, std::vector<std::string>(names.begin(), names.end()));
  SceneConfig config;
  config.scenes_dir = kScenes;
  SimRobotConfig robot_config;
  robot_config.gripper_width_initial = 0.05;
  for (const Vec7& q : {pandaHome(), Vec7((Vec7() << 0.6, 0.3, -0.4, -1.6, 0.5, 1.9, -0.3).finished())}) {
    auto world = World::fromXml(buildSceneMjcf(config), "robot scene");
    robot_config.q_initial = q;
    SimRobot robot(*world, chain, robot_config);
    world->forward();
    RgbdCamera camera(*world, "rgbd", 640, 360);
    RgbdFrame frame;
    ASSERT_TRUE(camera.capture(frame));
    model.pose(q, robot.gripperWidth());
    const mjModel* m = world->model();
    int robot_pixels = 0, on_surface = 0, other_pixels = 0, other_inside = 0;
    for (int v = 0; v < 360; ++v)
      for (int u = 0; u < 640; ++u) {
        const int i = frame.index(u, v);
        if (!(frame.depth[i] > 0) || frame.segmentation[i] < 0) continue;
        const Eigen::Vector3d p = frame.T_base_camera * deprojectPixel(frame.intrinsics, u, v, frame.depth[i]);
        const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[frame.segmentation[i]]);
        const bool is_robot = body && std::string(body).rfind("panda_", 0) == 0;
        const double d = model.distance(p, 0.05);
        if (is_robot) ++robot_pixels, on_surface += std::abs(d) < 0.004;  // tessellation: 16 slices, 8 stacks
        else ++other_pixels, other_inside += d < -0.001;
      }
    std::printf("q %s: %d robot pixels, %.4f within 4 mm of the model; %d other pixels, %d inside it\n",
                q == pandaHome() ? "home" : "other", robot_pixels, double(on_surface) / robot_pixels, other_pixels, other_inside);
    EXPECT_GT(robot_pixels, 5000);
    EXPECT_GT(double(on_surface) / robot_pixels, 0.99);
    EXPECT_LT(other_inside, other_pixels / 1000);  // only where the robot base meets the table
  }
}

TEST(RobotBodyModel, AUrdfWithAJointNotOnTheArmOrAMeshIsRefused) {
  const UrdfModel urdf = loadUrdfFile(pandaUrdfPath(kScenes));
  EXPECT_THROW(RobotBodyModel(urdf, {"panda_joint1"}), InputError);
  std::string xml = urdf.xml;
  xml.replace(xml.find("<box size=\"0.02 0.014 0.054\"/>"), 29, "<mesh filename=\"finger.stl\"/>");
  const auto names = KinematicChain::fromUrdf(urdf).jointNames();
  EXPECT_THROW(RobotBodyModel(parseUrdf(xml, "mesh.urdf"), std::vector<std::string>(names.begin(), names.end())), InputError);
}

}  // namespace
}  // namespace handover
