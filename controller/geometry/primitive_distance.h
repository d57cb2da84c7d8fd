#pragma once
// Signed distances to the primitives the scene is made of (positive outside): the robot's collision terms
// (templates over SIMD lanes and doubles alike) and the posed boxes, capsules and cylinders of objects and
// the human hand (doubles). One namespace for all, so each shape has one distance.
#include <algorithm>
#include <cmath>

#include "controller/common/simd.h"
#include "controller/common/types.h"

namespace handover::geometry {

template <typename V>
V norm3(V x, V y, V z) {
  return simd::vsqrt(x * x + y * y + z * z);
}

// Signed distance from a point to an axis-aligned box (negative inside).
template <typename V, typename S>
V boxDistance(const V p[3], const S c[3], const S h[3]) {
  using simd::vabs;
  using simd::vmax;
  using simd::vmin;
  const V qx = vabs(p[0] - c[0]) - h[0], qy = vabs(p[1] - c[1]) - h[1], qz = vabs(p[2] - c[2]) - h[2];
  const V ox = vmax(qx, V{}), oy = vmax(qy, V{}), oz = vmax(qz, V{});
  return norm3(ox, oy, oz) + vmin(vmax(qx, vmax(qy, qz)), V{});
}

// Squared distance from a point outside an axis-aligned box to it (0 inside).
template <typename V, typename S>
V boxOutsideDistance2(const V p[3], const S c[3], const S h[3]) {
  using simd::vabs;
  using simd::vmax;
  const V ox = vmax(vabs(p[0] - c[0]) - h[0], V{}), oy = vmax(vabs(p[1] - c[1]) - h[1], V{}),
          oz = vmax(vabs(p[2] - c[2]) - h[2], V{});
  return ox * ox + oy * oy + oz * oz;
}

// The segment a-b, its direction and inverse squared length computed once (the inner loops only project).
template <typename S>
struct Segment {
  S a[3] = {}, ab[3] = {}, inv_len2 = S(0);
  Segment() = default;
  Segment(const S from[3], const S to[3]) {
    for (int r = 0; r < 3; ++r) {
      a[r] = from[r];
      ab[r] = to[r] - from[r];
    }
    const S len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    inv_len2 = len2 > S(0) ? S(1) / len2 : S(0);
  }
  // Squared distance from a point to the segment's line (at most that to the segment).
  template <typename V>
  V lineDistance2(const V p[3]) const {
    const V ax = p[0] - a[0], ay = p[1] - a[1], az = p[2] - a[2];
    const V along = ax * ab[0] + ay * ab[1] + az * ab[2];
    return (ax * ax + ay * ay + az * az) - along * along * inv_len2;
  }
  // Squared distance from a point to the segment.
  template <typename V>
  V distance2(const V p[3]) const {
    using simd::vmax;
    using simd::vmin;
    const V ax = p[0] - a[0], ay = p[1] - a[1], az = p[2] - a[2];
    V t = (ax * ab[0] + ay * ab[1] + az * ab[2]) * inv_len2;
    t = vmin(vmax(t, V{}), V{} + S(1));
    const V x = ax - t * ab[0], y = ay - t * ab[1], z = az - t * ab[2];
    return x * x + y * y + z * z;
  }
};

// Box with half extents h in its own frame T (the point is in the parent frame).
inline double boxDistance(const Pose& T, const Eigen::Vector3d& h, const Eigen::Vector3d& p_parent) {
  const Eigen::Vector3d p = T.inverse() * p_parent;
  const double centre[3] = {0.0, 0.0, 0.0};
  return boxDistance(p.data(), centre, h.data());
}

// The point of segment a-b nearest to p.
inline Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Segment a-b with radius r (a capsule).
inline double capsuleDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const Eigen::Vector3d& p) {
  return (p - closestOnSegment(a, b, p)).norm() - r;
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
