#pragma once
// Point-cloud clean-up for grasp generation: voxel downsampling, removal of isolated points, and surface
// normals from the local covariance, turned toward the camera.
#include <vector>

#include "controller/common/types.h"

namespace handover {

// One point per occupied cell of size `cell`: the mean of its points. Output in a fixed order.
std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points, double cell);
// Keeps the points with at least `min_neighbours` others within `radius`.
std::vector<Eigen::Vector3d> removeIsolated(const std::vector<Eigen::Vector3d>& points, double radius, int min_neighbours);
// Unit normal per point from the smallest eigenvector of its neighbours' covariance (within `radius`),
// pointing toward `viewpoint`; zero where fewer than 3 neighbours.
std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points, double radius,
                                             const Eigen::Vector3d& viewpoint);

}  // namespace handover
