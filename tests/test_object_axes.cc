// Object axes from seen normals: a box seen on three faces of similar area gives its own axes (the
// normals' scatter would not), a cylinder's side its axis.
#include <gtest/gtest.h>

#include "perception/vision/cloud_filter.h"
#include "perception/vision/object_axes.h"

namespace handover {
namespace {

const Eigen::Vector3d kCamera(0.1, -1.1, 0.9);

// The largest angle (degrees) between an expected axis and the nearest returned one (sign-free).
double worstAxisError(const std::vector<Eigen::Vector3d>& axes, const Eigen::Matrix3d& expected) {
  double worst = 0;
  for (int k = 0; k < 3; ++k) {
    double best = 0;
    for (const Eigen::Vector3d& a : axes) best = std::max(best, std::abs(a.dot(expected.col(k))));
    worst = std::max(worst, std::acos(std::min(1.0, best)) * 180 / M_PI);
  }
  return worst;
}

TEST(ObjectAxes, ABoxSeenOnThreeFacesGivesItsOwnAxes) {
  // 7 x 12 x 9 cm (the household box) turned 20 degrees: the -y, top and -x faces in view, similar areas.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d c(0.6, 0, 0.35), half(0.035, 0.06, 0.045);
  std::vector<Eigen::Vector3d> p;
  for (double a = -1; a <= 1 + 1e-9; a += 0.05)
    for (double b = -1; b <= 1 + 1e-9; b += 0.05) {
      p.push_back(c + R * Eigen::Vector3d(a * half.x(), -half.y(), b * half.z()));
      p.push_back(c + R * Eigen::Vector3d(a * half.x(), b * half.y(), half.z()));
      p.push_back(c + R * Eigen::Vector3d(-half.x(), a * half.y(), b * half.z()));
    }
  const std::vector<Eigen::Vector3d> cloud = voxelDownsample(p, 0.008);
  const std::vector<Eigen::Vector3d> normals = estimateNormals(cloud, 0.02, kCamera);
  const std::vector<Eigen::Vector3d> axes = objectAxes(normals);
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_NEAR(axes[0].cross(axes[1]).dot(axes[2]), 1.0, 1e-9);  // orthonormal, right-handed
  const double error = worstAxisError(axes, R);
  ObjectAxesConfig scatter_only;
  scatter_only.first_support = 1.1;  // no mode is ever enough: the scatter's eigenvectors
  const double scatter_error = worstAxisError(objectAxes(normals, scatter_only), R);
  std::printf("box axes within %.2f degrees (the scatter's eigenvectors: %.1f)\n", error, scatter_error);
  EXPECT_LT(error, 5.0);
  EXPECT_GT(scatter_error, 10.0);
}

TEST(ObjectAxes, ACylindersSideGivesItsAxis) {
  // A bottle lying along x, its side seen from the camera (no caps).
  std::vector<Eigen::Vector3d> p;
  for (double x = -0.08; x <= 0.08; x += 0.004)
    for (double t = -2.2; t <= 0.6; t += 0.08) p.push_back({0.6 + x, 0.025 * std::cos(t), 0.3 + 0.025 * std::sin(t)});
  const std::vector<Eigen::Vector3d> normals = estimateNormals(voxelDownsample(p, 0.006), 0.02, kCamera);
  const std::vector<Eigen::Vector3d> axes = objectAxes(normals);
  double along = 0;
  for (const Eigen::Vector3d& a : axes) along = std::max(along, std::abs(a.x()));
  EXPECT_GT(along, std::cos(10 * M_PI / 180));
}

TEST(ObjectAxes, TooFewNormalsGiveTheBaseAxes) {
  const std::vector<Eigen::Vector3d> none{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
  const std::vector<Eigen::Vector3d> axes = objectAxes(none);
  EXPECT_EQ(axes[0], Eigen::Vector3d::UnitX());
  EXPECT_EQ(axes[2], Eigen::Vector3d::UnitZ());
}

}  // namespace
}  // namespace handover
