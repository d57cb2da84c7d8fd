#include "perception/vision/cloud_filter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "perception/vision/voxel_index.h"

namespace handover {

std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points, double cell) {
  // Sort by cell key (x, y, z packed), then average each run.
  const auto coord = [cell](double v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell)) + (1 << 20)) & 0x1FFFFF; };
  std::vector<std::pair<std::uint64_t, int>> keyed(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    keyed[i] = {(coord(points[i].x()) << 42) | (coord(points[i].y()) << 21) | coord(points[i].z()), static_cast<int>(i)};
  std::sort(keyed.begin(), keyed.end());
  std::vector<Eigen::Vector3d> out;
  for (size_t s = 0; s < keyed.size();) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t e = s;
    for (; e < keyed.size() && keyed[e].first == keyed[s].first; ++e) sum += points[keyed[e].second];
    out.push_back(sum / static_cast<double>(e - s));
    s = e;
  }
  return out;
}

std::vector<Eigen::Vector3d> removeIsolated(const std::vector<Eigen::Vector3d>& points, double radius, int min_neighbours) {
  VoxelIndex index(radius);
  index.build(points);
  std::vector<char> keep(points.size(), 0);
  const double r2 = radius * radius;
  index.forEachCell([&](const std::vector<int>& members, const std::vector<int>& around) {
    for (int i : members) {
      int neighbours = -1;  // the point itself
      for (int j : around) neighbours += (points[j] - points[i]).squaredNorm() <= r2;
      keep[i] = neighbours >= min_neighbours;
    }
  });
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < points.size(); ++i)
    if (keep[i]) out.push_back(points[i]);
  return out;
}

std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points, double radius,
                                             const Eigen::Vector3d& viewpoint) {
  VoxelIndex index(radius);
  index.build(points);
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  const double r2 = radius * radius;
  index.forEachCell([&](const std::vector<int>& members, const std::vector<int>& around) {
    for (int i : members) {
      // The neighbours' scatter about the point itself (small numbers: well conditioned).
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
      int n = 0;
      for (int j : around) {
        const Eigen::Vector3d d = points[j] - points[i];
        if (d.squaredNorm() > r2) continue;
        sum += d;
        second.noalias() += d * d.transpose();
        ++n;
      }
      if (n < 3) continue;
      const Eigen::Vector3d mean = sum / n;
      const Eigen::Matrix3d covariance = second / n - mean * mean.transpose();
      // Closed-form 3x3 eigen decomposition: a tenth of the iterative solver's time, ample for normals.
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(covariance);
      Eigen::Vector3d normal = eig.eigenvectors().col(0);  // smallest eigenvalue first
      if (normal.dot(viewpoint - points[i]) < 0) normal = -normal;
      normals[i] = normal.normalized();
    }
  });
  return normals;
}

}  // namespace handover
