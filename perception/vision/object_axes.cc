#include "perception/vision/object_axes.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace handover {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The direction (sign-free) with the most normals within the cone, among `candidates`; its mean
// normal and its count.
std::pair<Eigen::Vector3d, int> mode(const std::vector<Eigen::Vector3d>& normals, const std::vector<int>& candidates, double cos_cone,
                                     int max_samples) {
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  int best_count = 0;
  const size_t stride = std::max<size_t>(1, candidates.size() / static_cast<size_t>(max_samples));
  for (size_t k = 0; k < candidates.size(); k += stride) {
    const Eigen::Vector3d& c = normals[candidates[k]];
    int count = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int j : candidates) {
      const double d = c.dot(normals[j]);
      if (std::abs(d) >= cos_cone) ++count, sum += d >= 0 ? normals[j] : Eigen::Vector3d(-normals[j]);
    }
    if (count > best_count) best_count = count, best = sum.normalized();
  }
  return {best, best_count};
}

}  // namespace

std::vector<Eigen::Vector3d> objectAxes(const std::vector<Eigen::Vector3d>& normals, const ObjectAxesConfig& c) {
  std::vector<int> valid;
  for (size_t i = 0; i < normals.size(); ++i)
    if (normals[i].squaredNorm() > 0.5) valid.push_back(static_cast<int>(i));
  if (valid.size() < 3) return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const double cos_cone = std::cos(c.cone_deg * kPi / 180), sin_cone = std::sin(c.cone_deg * kPi / 180);
  const double n = static_cast<double>(valid.size());
  const auto [first, first_count] = mode(normals, valid, cos_cone, c.max_samples);
  if (first_count >= c.first_support * n) {
    std::vector<int> perpendicular;
    for (int i : valid)
      if (std::abs(normals[i].dot(first)) <= sin_cone) perpendicular.push_back(i);
    const auto [second_raw, second_count] = mode(normals, perpendicular, cos_cone, c.max_samples);
    if (second_count >= c.second_support * n) {
      const Eigen::Vector3d second = (second_raw - second_raw.dot(first) * first).normalized();
      return {first, second, first.cross(second)};
    }
  }
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i : valid) scatter += normals[i] * normals[i].transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  return {eig.eigenvectors().col(2), eig.eigenvectors().col(1), eig.eigenvectors().col(0)};
}

}  // namespace handover
