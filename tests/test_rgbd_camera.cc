// Off-screen RGBD camera: metric depth, deprojection to the base frame, segmentation ids.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "controller/common/input_error.h"
#include "controller/kinematics/kinematic_chain.h"
#include "perception/point_cloud.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;
const Eigen::Vector3d kBoxCentre(0.55, 0.10, 0.25), kBoxHalf(0.05, 0.04, 0.03);

class RgbdCameraTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SceneConfig config;
    config.scenes_dir = kScenes;
    config.extra_mjcf.push_back("<mujoco><worldbody><geom name='probe_box' type='box' pos='" + vec(kBoxCentre) +
                                "' size='" + vec(kBoxHalf) + "' rgba='0.2 0.7 0.3 1'/></worldbody></mujoco>");
    world_ = World::fromXml(buildSceneMjcf(config), "camera test scene");
    robot_ = std::make_unique<SimRobot>(*world_, chain_);
    camera_ = std::make_unique<RgbdCamera>(*world_, "rgbd", 1280, 720);
    ASSERT_TRUE(camera_->capture(frame_));
  }
  static std::string vec(const Eigen::Vector3d& v) {
    return std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z());
  }
  // Pixel where a base-frame point projects.
  Eigen::Vector2i project(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d c = frame_.T_base_camera.inverse() * p;
    const CameraIntrinsics& K = frame_.intrinsics;
    return {static_cast<int>(std::lround(K.fx * c.x() / c.z() + K.cx)), static_cast<int>(std::lround(K.fy * c.y() / c.z() + K.cy))};
  }

  KinematicChain chain_ = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  std::unique_ptr<World> world_;
  std::unique_ptr<SimRobot> robot_;
  std::unique_ptr<RgbdCamera> camera_;
  RgbdFrame frame_;
};

TEST_F(RgbdCameraTest, IntrinsicsMatchTheAzureKinectLikeFieldOfView) {
  const CameraIntrinsics& K = frame_.intrinsics;
  EXPECT_EQ(K.width, 1280);
  EXPECT_EQ(K.height, 720);
  const double fovx = 2 * std::atan(0.5 * K.width / K.fx) * 180 / M_PI;
  const double fovy = 2 * std::atan(0.5 * K.height / K.fy) * 180 / M_PI;
  EXPECT_NEAR(fovy, 59.0, 1e-9);
  EXPECT_NEAR(fovx, 90.0, 1.0);
  EXPECT_EQ(frame_.rgb.size(), 1280u * 720u * 3u);
  // The optical axis points at the configured target.
  const Eigen::Vector3d axis = frame_.T_base_camera.linear().col(2);
  const Eigen::Vector3d to_target = (CameraConfig{}.target - frame_.T_base_camera.translation()).normalized();
  EXPECT_GT(axis.dot(to_target), 1 - 1e-9);
}

TEST_F(RgbdCameraTest, DepthOfTheTableTopPlaneWithinOneMillimetre) {
  const int table = world_->id(mjOBJ_GEOM, "table_top");
  const CameraIntrinsics& K = frame_.intrinsics;
  const Eigen::Vector3d origin = frame_.T_base_camera.translation();
  int checked = 0;
  double max_err = 0;
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const int i = frame_.index(u, v);
      if (frame_.segmentation[i] != table) continue;
      // Analytic depth: the pixel's ray meets the plane z = 0.
      const Eigen::Vector3d ray = frame_.T_base_camera.linear() * deprojectPixel(K, u, v, 1.0);
      const double z = -origin.z() / ray.z();
      const Eigen::Vector3d hit = origin + z * ray;
      if (hit.x() < -0.14 || hit.x() > 0.84 || std::abs(hit.y()) > 0.59) continue;  // the top, not an edge
      max_err = std::max(max_err, std::abs(frame_.depth[i] - z));
      ++checked;
    }
  }
  EXPECT_GT(checked, 50000);
  EXPECT_LT(max_err, 1e-3);
  std::printf("table plane: %d pixels, max depth error %.3f mm\n", checked, max_err * 1e3);
}

TEST_F(RgbdCameraTest, DeprojectedCentreOfAKnownBoxWithinTwoMillimetres) {
  const PointCloud cloud = toPointCloud(frame_, world_->id(mjOBJ_GEOM, "probe_box"));
  ASSERT_GT(cloud.points.size(), 1000u);
  Eigen::Vector3d lo = cloud.points[0], hi = cloud.points[0];
  for (const Eigen::Vector3d& p : cloud.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Three faces are visible, so the points span the box on every axis.
  const Eigen::Vector3d centre = (lo + hi) / 2;
  std::printf("box: %zu points, centre error %.2f mm\n", cloud.points.size(), (centre - kBoxCentre).norm() * 1e3);
  EXPECT_LT((centre - kBoxCentre).norm(), 2e-3);
  EXPECT_LT(((hi - lo) / 2 - kBoxHalf).cwiseAbs().maxCoeff(), 3e-3);
}

TEST_F(RgbdCameraTest, SegmentationIdsMatchTheGeomsSeen) {
  const int box = world_->id(mjOBJ_GEOM, "probe_box");
  // Every box pixel deprojects onto the box's surface.
  const PointCloud cloud = toPointCloud(frame_, box);
  double worst = 0;
  for (const Eigen::Vector3d& p : cloud.points) {
    const Eigen::Vector3d d = (p - kBoxCentre).cwiseAbs() - kBoxHalf;  // <= 0 inside on each axis
    worst = std::max(worst, std::max(d.maxCoeff(), -d.maxCoeff()));   // distance from the surface
  }
  EXPECT_LT(worst, 3e-3);
  // The pixel at the top face's centre is the box; a pixel beside the box on the table is the table.
  const Eigen::Vector2i top = project(kBoxCentre + Eigen::Vector3d(0, 0, kBoxHalf.z()));
  EXPECT_EQ(frame_.segmentation[frame_.index(top.x(), top.y())], box);
  const Eigen::Vector2i beside = project(Eigen::Vector3d(0.55, -0.25, 0.0));
  EXPECT_EQ(frame_.segmentation[frame_.index(beside.x(), beside.y())], world_->id(mjOBJ_GEOM, "table_top"));
  // Robot geoms are in view and are labelled with geoms of robot bodies; nothing has an invalid id.
  std::set<int> ids(frame_.segmentation.begin(), frame_.segmentation.end());
  int robot_geoms = 0;
  for (int id : ids) {
    ASSERT_TRUE(id == RgbdFrame::kBackground || (id >= 0 && id < world_->model()->ngeom)) << id;
    if (id < 0) continue;
    const char* body = mj_id2name(world_->model(), mjOBJ_BODY, world_->model()->geom_bodyid[id]);
    robot_geoms += body && std::string(body).rfind("panda_", 0) == 0;
  }
  EXPECT_GE(robot_geoms, 5);
  EXPECT_TRUE(ids.count(world_->id(mjOBJ_GEOM, "floor")));
}

TEST_F(RgbdCameraTest, ARegionRendersTheSamePixelsAsTheFullImageAndNothingElse) {
  // The region around the probe box, off-centre (the frustum is off-axis).
  const Eigen::Vector2i c = project(kBoxCentre);
  const PixelRect region{c.x() - 150, c.y() - 90, c.x() + 110, c.y() + 70};
  RgbdFrame part;
  ASSERT_TRUE(camera_->capture(part, region));
  EXPECT_EQ(part.valid.u0, region.u0);
  EXPECT_EQ(part.valid.v1, region.v1);
  const int w = frame_.intrinsics.width;
  long inside = 0, same_depth = 0, same_id = 0, outside_empty = 0, outside = 0;
  double worst = 0;
  for (int v = 0; v < frame_.intrinsics.height; ++v)
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      if (u >= region.u0 && u < region.u1 && v >= region.v0 && v < region.v1) {
        ++inside;
        const double d = std::abs(part.depth[i] - frame_.depth[i]);
        worst = std::max(worst, d);
        same_depth += d < 1e-4;
        same_id += part.segmentation[i] == frame_.segmentation[i];
      } else {
        ++outside;
        outside_empty += part.depth[i] == 0 && part.segmentation[i] == RgbdFrame::kBackground && part.rgb[3 * i] == 0;
      }
    }
  std::printf("region %ldpx: depth within 0.1 mm %.4f, same id %.4f, largest depth difference %.4f m\n", inside,
              double(same_depth) / inside, double(same_id) / inside, worst);
  EXPECT_GT(double(same_depth) / inside, 0.998);  // pixels on edges may round to the other side
  EXPECT_GT(double(same_id) / inside, 0.998);
  EXPECT_EQ(outside_empty, outside);
  EXPECT_TRUE(camera_->capture(part, PixelRect{}));  // an empty region: a frame without returns
  EXPECT_EQ(*std::max_element(part.depth.begin(), part.depth.end()), 0.0f);
}

TEST_F(RgbdCameraTest, ResolutionMustFitTheOffscreenBuffer) {
  EXPECT_THROW(RgbdCamera(*world_, "rgbd", 4000, 3000), InputError);
  EXPECT_THROW(RgbdCamera(*world_, "no_such_camera", 64, 64), InputError);
}

}  // namespace
}  // namespace handover
