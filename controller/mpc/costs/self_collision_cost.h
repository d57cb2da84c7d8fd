#pragma once
// Self collision between spheres of the configured link pairs: weight * sum max(0, r_a + r_b - |c_a - c_b|),
// each pair's bounding spheres tested first.
#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"
#include "controller/geometry/primitive_distance.h"

namespace handover {

struct SelfCollisionCostConfig {
  double weight = 5000.0;
};
inline void fields(ConfigFields& f, SelfCollisionCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
}

class SelfCollisionCost final : public CostTermT<SelfCollisionCost> {
 public:
  SelfCollisionCost(const RolloutKinematics& kin, const SelfCollisionCostConfig& c)
      : CostTermT("self_collision"), kin_(kin), c_(c) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>&, V& cost) const {
    const CollisionModel& cm = kin_.collision();
    V sum = V{};
    for (const auto& [a, b] : cm.self_pairs) {
      const V* ba = k.bound[a];
      const V* bb = k.bound[b];
      const V dx = ba[0] - bb[0], dy = ba[1] - bb[1], dz = ba[2] - bb[2];
      const S reach = kin_.boundRadius<S>(a) + kin_.boundRadius<S>(b);
      if (!simd::anyPositive(reach * reach - (dx * dx + dy * dy + dz * dz))) continue;  // squared: no root
      kin_.needSpheres(k, a);
      kin_.needSpheres(k, b);
      const CollisionModel::Link& la = cm.links[a];
      const CollisionModel::Link& lb = cm.links[b];
      for (int i = la.first; i < la.first + la.count; ++i)
        for (int j = lb.first; j < lb.first + lb.count; ++j) {
          const V d = geometry::norm3(k.sphere[i][0] - k.sphere[j][0], k.sphere[i][1] - k.sphere[j][1],
                                      k.sphere[i][2] - k.sphere[j][2]);
          sum = sum + simd::vmax(kin_.radius<S>(i) + kin_.radius<S>(j) - d, V{});
        }
    }
    cost = cost + sum * static_cast<S>(c_.weight);
  }

 private:
  const RolloutKinematics& kin_;
  SelfCollisionCostConfig c_;
};

}  // namespace handover
