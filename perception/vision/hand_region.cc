#include "perception/vision/hand_region.h"

#include <algorithm>

namespace handover {

void fields(ConfigFields& f, HandRegionConfig& c) {
  f.field("palm_radius", c.palm_radius, 0.05, 1);
  f.field("forearm_radius", c.forearm_radius, 0.01, 0.5);
}

bool inHandRegion(const HandRegionConfig& c, const HandObservation& hand, const Eigen::Vector3d& p, double margin) {
  const double palm = c.palm_radius + margin;
  if ((p - hand.p_base_hand).squaredNorm() <= palm * palm) return true;
  if (!hand.p_base_wrist) return false;
  const Eigen::Vector3d a = *hand.p_base_wrist, b = hand.p_base_elbow.value_or(a);
  const Eigen::Vector3d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  const double arm = c.forearm_radius + margin;
  return (p - (a + t * ab)).squaredNorm() <= arm * arm;
}

PixelRect handRegionRect(const HandRegionConfig& c, const HandObservation& hand, const CameraIntrinsics& K,
                         const Pose& T_base_camera, double margin) {
  if (!hand.tracked) return PixelRect{};
  PixelRect r = sphereImageRect(K, T_base_camera, hand.p_base_hand, c.palm_radius + margin);
  auto join = [&r](const PixelRect& s) {
    if (s.empty()) return;
    if (r.empty()) {
      r = s;
      return;
    }
    r = PixelRect{std::min(r.u0, s.u0), std::min(r.v0, s.v0), std::max(r.u1, s.u1), std::max(r.v1, s.v1)};
  };
  // The forearm capsule is covered by spheres along it, no further apart than its radius.
  if (hand.p_base_wrist) {
    const Eigen::Vector3d a = *hand.p_base_wrist, b = hand.p_base_elbow.value_or(a);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / c.forearm_radius)));
    for (int i = 0; i <= n; ++i)
      join(sphereImageRect(K, T_base_camera, a + (b - a) * (static_cast<double>(i) / n), c.forearm_radius * 1.12 + margin));
  }
  return r;
}

}  // namespace handover
