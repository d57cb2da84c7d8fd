// Deprojection on a synthetic frame (no renderer): a fronto-parallel plane and a segment filter.
#include <gtest/gtest.h>

#include "perception/point_cloud.h"

namespace handover {
namespace {

RgbdFrame planeFrame(double z) {
  RgbdFrame f;
  f.intrinsics = {64, 48, 50.0, 50.0, 31.5, 23.5};
  f.depth.assign(64 * 48, static_cast<float>(z));
  f.segmentation.assign(64 * 48, RgbdFrame::kBackground);
  for (int v = 10; v < 20; ++v)
    for (int u = 30; u < 40; ++u) f.segmentation[f.index(u, v)] = 7;
  f.depth[f.index(0, 0)] = 0.0f;  // no return
  f.T_base_camera.translation() = Eigen::Vector3d(1, 2, 3);
  return f;
}

TEST(PointCloud, DeprojectsAPlaneIntoTheBaseFrame) {
  const RgbdFrame f = planeFrame(2.0);
  const PointCloud cloud = toPointCloud(f);
  ASSERT_EQ(cloud.points.size(), 64u * 48u - 1u);
  for (const Eigen::Vector3d& p : cloud.points) EXPECT_NEAR(p.z(), 5.0, 1e-6);
  // Pixel (31.5, 23.5) is the principal point; pixel (63, 47) lies 31.5 px right and 23.5 px down of it.
  const Eigen::Vector3d corner = cloud.points.back();
  EXPECT_NEAR(corner.x(), 1 + 31.5 / 50.0 * 2.0, 1e-6);
  EXPECT_NEAR(corner.y(), 2 + 23.5 / 50.0 * 2.0, 1e-6);
}

TEST(PointCloud, KeepsOnlyTheRequestedSegmentAndStride) {
  const RgbdFrame f = planeFrame(1.0);
  EXPECT_EQ(toPointCloud(f, 7).points.size(), 100u);
  EXPECT_EQ(toPointCloud(f, 7, 2).points.size(), 25u);
  EXPECT_EQ(toPointCloud(f, 8).points.size(), 0u);
  RgbdFrame no_seg = f;
  no_seg.segmentation.clear();
  EXPECT_THROW(toPointCloud(no_seg, 7), std::invalid_argument);
  EXPECT_THROW(toPointCloud(f, kAllSegments, 0), std::invalid_argument);
}

}  // namespace
}  // namespace handover
