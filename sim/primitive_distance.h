#pragma once
// Signed distance from a point to the primitives objects and the hand are made of (positive outside).
#include <algorithm>
#include <cmath>

#include "controller/common/types.h"

namespace handover::geometry {

// Box with half extents h in its own frame T (the point is in the parent frame).
inline double boxDistance(const Pose& T, const Eigen::Vector3d& h, const Eigen::Vector3d& p_parent) {
  const Eigen::Vector3d p = T.inverse() * p_parent;
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Segment a-b with radius r (a capsule).
inline double capsuleDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm() - r;
}

// Cylinder along its frame's z: radius r, half length h.
inline double cylinderDistance(const Pose& T, double r, double h, const Eigen::Vector3d& p_parent) {
  const Eigen::Vector3d p = T.inverse() * p_parent;
  const Eigen::Vector2d d(std::hypot(p.x(), p.y()) - r, std::abs(p.z()) - h);
  return std::min(std::max(d.x(), d.y()), 0.0) + d.cwiseMax(0.0).norm();
}

// Distance from a segment a-b to a sphere's surface (negative inside): for occlusion lines.
inline double segmentSphereDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double r) {
  return capsuleDistance(a, b, 0.0, c) - r;
}

}  // namespace handover::geometry
