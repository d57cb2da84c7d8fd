// Cloud clean-up and registration: voxel downsampling, isolated points, normals, Kabsch and ICP.
#include <gtest/gtest.h>

#include <random>

#include "perception/vision/cloud_filter.h"
#include "perception/vision/rigid_icp.h"

namespace handover {
namespace {

// The visible faces of a box (front -y and top +z), sampled on a 2 mm grid.
std::vector<Eigen::Vector3d> boxFaces(const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  std::vector<Eigen::Vector3d> p;
  for (double x = -half.x(); x <= half.x(); x += 0.002) {
    for (double z = -half.z(); z <= half.z(); z += 0.002) p.push_back(centre + Eigen::Vector3d(x, -half.y(), z));
    for (double y = -half.y(); y <= half.y(); y += 0.002) p.push_back(centre + Eigen::Vector3d(x, y, half.z()));
  }
  return p;
}

TEST(CloudFilter, VoxelDownsampleKeepsOnePointPerOccupiedCell) {
  const std::vector<Eigen::Vector3d> dense = boxFaces({0.5, 0, 0.3}, {0.03, 0.08, 0.1});
  const std::vector<Eigen::Vector3d> sparse = voxelDownsample(dense, 0.01);
  EXPECT_LT(sparse.size(), dense.size() / 10);
  EXPECT_GT(sparse.size(), 100u);
  // Means stay on the surfaces: within a cell of some original point.
  for (const Eigen::Vector3d& s : sparse) {
    double best = 1;
    for (const Eigen::Vector3d& d : dense) best = std::min(best, (d - s).norm());
    EXPECT_LT(best, 0.01);
  }
  EXPECT_EQ(voxelDownsample(dense, 0.01), voxelDownsample(dense, 0.01));  // deterministic
}

TEST(CloudFilter, IsolatedPointsGoAndSurfacesStay) {
  std::vector<Eigen::Vector3d> cloud = voxelDownsample(boxFaces({0.5, 0, 0.3}, {0.03, 0.08, 0.1}), 0.008);
  const size_t surface = cloud.size();
  cloud.push_back({0.9, 0.4, 0.6});  // a flying pixel
  cloud.push_back({0.9, 0.41, 0.6});
  const std::vector<Eigen::Vector3d> kept = removeIsolated(cloud, 0.02, 3);
  EXPECT_EQ(kept.size(), surface);
}

TEST(CloudFilter, NormalsOfAFaceAreItsNormalTurnedTowardTheViewpoint) {
  const std::vector<Eigen::Vector3d> cloud = voxelDownsample(boxFaces({0.5, 0, 0.3}, {0.03, 0.08, 0.1}), 0.006);
  const std::vector<Eigen::Vector3d> normals = estimateNormals(cloud, 0.015, Eigen::Vector3d(0.5, -1, 1));
  int front = 0, top = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud[i];
    const bool on_front = std::abs(p.y() + 0.08) < 1e-3 && p.z() < 0.38, on_top = std::abs(p.z() - 0.4) < 1e-3 && p.y() > -0.06;
    if (on_front && std::abs(p.x() - 0.5) < 0.02) {
      EXPECT_GT(normals[i].dot(-Eigen::Vector3d::UnitY()), 0.99) << p.transpose();
      ++front;
    }
    if (on_top && std::abs(p.x() - 0.5) < 0.02) {
      EXPECT_GT(normals[i].dot(Eigen::Vector3d::UnitZ()), 0.99) << p.transpose();
      ++top;
    }
  }
  EXPECT_GT(front, 10);
  EXPECT_GT(top, 10);
}

TEST(RigidIcp, KabschRecoversAKnownTransformAndIcpASmallMotion) {
  const std::vector<Eigen::Vector3d> a = voxelDownsample(boxFaces({0.5, 0, 0.3}, {0.03, 0.08, 0.1}), 0.005);
  Pose motion = Pose::Identity();
  motion.linear() = Eigen::AngleAxisd(0.12, Eigen::Vector3d(0.2, 0.3, 1).normalized()).toRotationMatrix();
  motion.translation() = Eigen::Vector3d(0.01, -0.008, 0.004);
  // About the box's centre, as a held object turns.
  const Pose about = Eigen::Translation3d(0.5, 0, 0.3) * motion * Eigen::Translation3d(-0.5, 0, -0.3);
  std::vector<Eigen::Vector3d> b;
  for (const Eigen::Vector3d& p : a) b.push_back(about * p);
  const Pose k = kabsch(a, b);
  EXPECT_LT((k.matrix() - about.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  // Point to plane (with the target's normals) converges to the motion; point to point, on faces that
  // slide along each other, stops millimetres short.
  const std::vector<Eigen::Vector3d> normals = estimateNormals(b, 0.015, Eigen::Vector3d(0.5, -1, 1));
  const IcpResult icp = alignRigid(a, b, Pose::Identity(), 0.02, 30, &normals);
  const IcpResult p2p = alignRigid(a, b, Pose::Identity(), 0.02, 30);
  std::printf("point to plane: %.5f m, %.5f rad off in %s; point to point: %.5f m off\n",
              (icp.motion.translation() - about.translation()).norm(), Eigen::AngleAxisd(icp.motion.linear().transpose() * about.linear()).angle(),
              icp.converged ? "convergence" : "no convergence", (p2p.motion.translation() - about.translation()).norm());
  EXPECT_TRUE(icp.converged);
  EXPECT_LT((icp.motion.translation() - about.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(icp.motion.linear().transpose() * about.linear()).angle(), 0.01);
  EXPECT_LT(icp.rms, 1e-3);
  // Too few points: the initial guess comes back.
  const IcpResult none = alignRigid({a[0], a[1]}, b, Pose::Identity(), 0.02, 10);
  EXPECT_TRUE(none.motion.isApprox(Pose::Identity()));
  EXPECT_FALSE(none.converged);
}

}  // namespace
}  // namespace handover
