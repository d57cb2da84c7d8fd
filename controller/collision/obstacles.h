#pragma once
// What the arm keeps clear of, as primitives in the robot base frame: the human hand as a sphere and
// capsules, the table as a box.
#include <algorithm>
#include <array>

#include "controller/common/types.h"
#include "controller/geometry/primitive_distance.h"

namespace handover {

struct CapsuleObstacle {  // the points within `radius` of the segment a-b
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// The tracked hand: the palm as a sphere and, where the tracker reports the joints, capsules over the
// fingers (palm centre to the middle fingertip), the thumb (to its tip) and the forearm (wrist to elbow):
// a sphere on the palm alone leaves the fingers, which reach past it, and the forearm unguarded.
struct HandObstacle {
  static constexpr int kMaxCapsules = 3;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the palm's
  double radius = 0.0;
  std::array<CapsuleObstacle, kMaxCapsules> capsules{};
  int num_capsules = 0;
  void addCapsule(const CapsuleObstacle& c) {
    if (num_capsules < kMaxCapsules && c.radius > 0) capsules[num_capsules++] = c;
  }
};

// Distance from p to the hand's surface (negative inside) and the unit direction away from the nearest
// part (zero where p lies on a part's core).
struct HandDistance {
  double distance = 0.0;
  Eigen::Vector3d away = Eigen::Vector3d::Zero();
};
inline HandDistance handDistance(const HandObstacle& h, const Eigen::Vector3d& p) {
  auto from = [&](const Eigen::Vector3d& core, double r) {
    const Eigen::Vector3d d = p - core;
    const double n = d.norm();
    return HandDistance{n - r, n > 1e-12 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::Zero()};
  };
  HandDistance best = from(h.centre, h.radius);
  for (int i = 0; i < h.num_capsules; ++i) {
    const CapsuleObstacle& c = h.capsules[i];
    const HandDistance d = from(geometry::closestOnSegment(c.a, c.b, p), c.radius);
    if (d.distance < best.distance) best = d;
  }
  return best;
}
inline double signedDistance(const HandObstacle& h, const Eigen::Vector3d& p) { return handDistance(h, p).distance; }

struct BoxObstacle {  // axis-aligned in the base frame
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

// Signed distance from p (base frame) to the box: negative inside.
inline double signedDistance(const BoxObstacle& b, const Eigen::Vector3d& p) {
  return geometry::boxDistance(p.data(), b.centre.data(), b.half_extents.data());
}

}  // namespace handover
