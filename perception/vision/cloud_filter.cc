#include "perception/vision/cloud_filter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "perception/vision/voxel_index.h"

namespace handover {

namespace {

// Point indices sorted by cell (x, y, z packed), for averaging each run.
std::vector<std::pair<std::uint64_t, int>> byCell(const std::vector<Eigen::Vector3d>& points, double cell) {
  const auto coord = [cell](double v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell)) + (1 << 20)) & 0x1FFFFF; };
  std::vector<std::pair<std::uint64_t, int>> keyed(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    keyed[i] = {(coord(points[i].x()) << 42) | (coord(points[i].y()) << 21) | coord(points[i].z()), static_cast<int>(i)};
  std::sort(keyed.begin(), keyed.end());
  return keyed;
}

}  // namespace

std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points, double cell) {
  std::vector<Eigen::Vector3d> out, normals;
  voxelDownsample(points, std::vector<Eigen::Vector3d>(points.size(), Eigen::Vector3d::Zero()), cell, out, normals);
  return out;
}

void voxelDownsample(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals, double cell,
                     std::vector<Eigen::Vector3d>& out_points, std::vector<Eigen::Vector3d>& out_normals) {
  const auto keyed = byCell(points, cell);
  out_points.clear();
  out_normals.clear();
  for (size_t s = 0; s < keyed.size();) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    size_t e = s;
    for (; e < keyed.size() && keyed[e].first == keyed[s].first; ++e) {
      sum += points[keyed[e].second];
      normal += normals[keyed[e].second];
    }
    out_points.push_back(sum / static_cast<double>(e - s));
    out_normals.push_back(normal.norm() > 1e-9 ? Eigen::Vector3d(normal.normalized()) : Eigen::Vector3d::Zero());
    s = e;
  }
}

void removeIsolated(std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& normals, double radius, int min_neighbours) {
  VoxelIndex index(radius);
  index.build(points);
  std::vector<char> keep(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    int neighbours = -1;  // the point itself
    index.forEachWithin(points[i], radius, [&](int) { ++neighbours; });
    keep[i] = neighbours >= min_neighbours;
  }
  size_t n = 0;
  for (size_t i = 0; i < points.size(); ++i)
    if (keep[i]) points[n] = points[i], normals[n] = normals[i], ++n;
  points.resize(n);
  normals.resize(n);
}

std::vector<Eigen::Vector3d> removeIsolated(const std::vector<Eigen::Vector3d>& points, double radius, int min_neighbours) {
  VoxelIndex index(radius);
  index.build(points);
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < points.size(); ++i) {
    int neighbours = -1;  // the point itself
    index.forEachWithin(points[i], radius, [&](int) { ++neighbours; });
    if (neighbours >= min_neighbours) out.push_back(points[i]);
  }
  return out;
}

std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points, double radius,
                                             const Eigen::Vector3d& viewpoint) {
  VoxelIndex index(radius);
  index.build(points);
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    int n = 0;
    index.forEachWithin(points[i], radius, [&](int j) {
      mean += points[j];
      second += points[j] * points[j].transpose();
      ++n;
    });
    if (n < 3) continue;
    mean /= n;
    const Eigen::Matrix3d covariance = second / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
    Eigen::Vector3d normal = eig.eigenvectors().col(0);  // smallest eigenvalue first
    if (normal.dot(viewpoint - points[i]) < 0) normal = -normal;
    normals[i] = normal.normalized();
  }
  return normals;
}

}  // namespace handover
