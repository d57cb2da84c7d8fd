#pragma once
// Penetration of the robot's spheres into an obstacle, summed: weight * sum max(0, r_i - distance_i).
// Signed distances are positive inside. Each link's bounding sphere is tested first: where no particle
// of the block can touch the obstacle with that link, its spheres are skipped.
#include "controller/mpc/cost_term.h"
#include "controller/mpc/costs/geometry.h"

namespace handover {

struct ObstacleCostConfig {
  double weight = 5000.0;  // the paper's constraint weight
  double margin = 0.0;     // m added to every robot sphere
  // >= 0: the TCP point too, as a sphere of this radius (m). The fingers carry no collision spheres, and
  // the TCP sits 5 cm beyond the hand's.
  double tcp_radius = -1.0;
};

// Shape provides active(g), distance(p, g): the signed distance from a point to its surface, and
// anyCloser(p, reach, g): whether any lane's distance is below reach > 0, tested on squared distances
// (no square root: the bounding-sphere test runs for every link and step).
template <typename Shape>
class SphereObstacleCost final : public CostTermT<SphereObstacleCost<Shape>> {
 public:
  SphereObstacleCost(std::string name, const RolloutKinematics& kin, const ObstacleCostConfig& c, Shape shape = {})
      : CostTermT<SphereObstacleCost<Shape>>(std::move(name)), kin_(kin), c_(c), shape_(shape) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>& g, V& cost) const {
    if (!shape_.active(g)) return;
    const S margin = static_cast<S>(c_.margin);
    V sum = V{};
    const CollisionModel& cm = kin_.collision();
    for (size_t l = 0; l < cm.links.size(); ++l) {
      if (!shape_.anyCloser(k.bound[l], kin_.boundRadius<S>(static_cast<int>(l)) + margin, g)) continue;
      kin_.needSpheres(k, static_cast<int>(l));
      for (int s = cm.links[l].first; s < cm.links[l].first + cm.links[l].count; ++s) {
        const S reach = kin_.radius<S>(s) + margin;
        if (!shape_.anyCloser(k.sphere[s], reach, g)) continue;  // most spheres near an obstacle still miss it
        sum = sum + simd::vmax(reach - shape_.distance(k.sphere[s], g), V{});
      }
    }
    if (c_.tcp_radius >= 0) sum = sum + simd::vmax(static_cast<S>(c_.tcp_radius) + margin - shape_.distance(k.tcp_p, g), V{});
    cost = cost + sum * static_cast<S>(c_.weight);
  }

 private:
  const RolloutKinematics& kin_;
  ObstacleCostConfig c_;
  Shape shape_;
};

struct TableShape {
  template <typename S>
  bool active(const PreparedGoals<S>& g) const { return g.has_table; }
  template <typename V, typename S>
  V distance(const V p[3], const PreparedGoals<S>& g) const { return geometry::boxDistance(p, g.table_c, g.table_h); }
  template <typename V, typename S>
  bool anyCloser(const V p[3], S reach, const PreparedGoals<S>& g) const {
    return simd::anyPositive(reach * reach - geometry::boxOutsideDistance2(p, g.table_c, g.table_h));
  }
};

struct HandShape {
  template <typename S>
  bool active(const PreparedGoals<S>& g) const { return g.has_hand; }
  template <typename V, typename S>
  V distance(const V p[3], const PreparedGoals<S>& g) const {
    return geometry::norm3(p[0] - g.hand_c[0], p[1] - g.hand_c[1], p[2] - g.hand_c[2]) - g.hand_r;
  }
  template <typename V, typename S>
  bool anyCloser(const V p[3], S reach, const PreparedGoals<S>& g) const {
    const V dx = p[0] - g.hand_c[0], dy = p[1] - g.hand_c[1], dz = p[2] - g.hand_c[2];
    const S r = reach + g.hand_r;
    return simd::anyPositive(r * r - (dx * dx + dy * dy + dz * dz));
  }
};

// The capsule from the camera to the hand centre: the robot must not come between them.
struct OcclusionShape {
  double radius = 0.05;  // m
  template <typename S>
  bool active(const PreparedGoals<S>& g) const { return g.has_camera && g.has_hand; }
  template <typename V, typename S>
  V distance(const V p[3], const PreparedGoals<S>& g) const {
    return geometry::segmentDistance(p, g.camera, g.hand_c) - static_cast<S>(radius);
  }
  template <typename V, typename S>
  bool anyCloser(const V p[3], S reach, const PreparedGoals<S>& g) const {
    const S r = reach + static_cast<S>(radius);
    return simd::anyPositive(r * r - geometry::segmentDistance2(p, g.camera, g.hand_c));
  }
};

}  // namespace handover
