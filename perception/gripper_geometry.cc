#include "perception/gripper_geometry.h"

#include <algorithm>
#include <cmath>

namespace handover {
namespace {

void addBoxSurface(const Eigen::Vector3d& c, const Eigen::Vector3d& h, double spacing, std::vector<Eigen::Vector3d>& out) {
  Eigen::Vector3i n;
  for (int i = 0; i < 3; ++i) n[i] = std::max(1, static_cast<int>(std::ceil(2 * h[i] / spacing)));
  for (int i = 0; i <= n.x(); ++i)
    for (int j = 0; j <= n.y(); ++j)
      for (int k = 0; k <= n.z(); ++k) {
        if (i != 0 && i != n.x() && j != 0 && j != n.y() && k != 0 && k != n.z()) continue;  // surface only
        out.push_back(c + Eigen::Vector3d(-h.x() + 2 * h.x() * i / n.x(), -h.y() + 2 * h.y() * j / n.y(), -h.z() + 2 * h.z() * k / n.z()));
      }
}

}  // namespace

std::vector<Eigen::Vector3d> GripperGeometry::fingerSurfacePoints(double side, double width, double spacing) const {
  std::vector<Eigen::Vector3d> points;
  addBoxSurface(fingerCentre(side, width), fingerHalfExtents(), spacing, points);
  return points;
}

std::vector<Eigen::Vector3d> GripperGeometry::surfacePoints(double width, double spacing) const {
  std::vector<Eigen::Vector3d> points;
  for (double side : {1.0, -1.0}) addBoxSurface(fingerCentre(side, width), fingerHalfExtents(), spacing, points);
  addBoxSurface(handCentre(), hand_half_extents, spacing, points);
  return points;
}

}  // namespace handover
