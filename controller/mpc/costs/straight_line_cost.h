#pragma once
// Straight-line cost (paper Eq. sl): weight * (1 - v_hat . g_hat), where v = J_v dq is the TCP velocity and
// g points from the TCP to the nearest goal position. Zero while the TCP barely moves; it fades out linearly
// within `fade_distance` of the goal, where turning in place to the goal orientation must stay cheap.
#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"
#include "controller/geometry/primitive_distance.h"

namespace handover {

struct StraightLineCostConfig {
  double weight = 30.0;       // paper
  double min_speed = 0.01;    // m/s below which the direction is undefined
  double fade_distance = 0.1; // m: full weight beyond it, zero at the goal
};
inline void fields(ConfigFields& f, StraightLineCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
  f.field("min_speed", c.min_speed, 0, 10);
  f.field("fade_distance", c.fade_distance, 1e-3, 10);
}

class StraightLineCost final : public CostTermT<StraightLineCost> {
 public:
  explicit StraightLineCost(const StraightLineCostConfig& c) : CostTermT("straight_line"), c_(c) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>& g, V& cost) const {
    if (g.num_tcp_goals == 0) return;
    V v[3];
    for (int r = 0; r < 3; ++r) {
      V acc = V{};
      for (int j = 0; j < kDof; ++j) acc = acc + k.J[r][j] * k.dq[j];
      v[r] = acc;
    }
    V best2 = V{} + S(1e30), gx = V{}, gy = V{}, gz = V{};
    for (int i = 0; i < g.num_tcp_goals; ++i) {
      const V dx = g.goal_p[i][0] - k.tcp_p[0], dy = g.goal_p[i][1] - k.tcp_p[1], dz = g.goal_p[i][2] - k.tcp_p[2];
      const V d2 = dx * dx + dy * dy + dz * dz;
      const auto nearer = d2 < best2;
      best2 = nearer ? d2 : best2;
      gx = nearer ? dx : gx;
      gy = nearer ? dy : gy;
      gz = nearer ? dz : gz;
    }
    const V speed = geometry::norm3(v[0], v[1], v[2]);
    const V dist = simd::vsqrt(best2);
    const V cosine = (v[0] * gx + v[1] * gy + v[2] * gz) / simd::vmax(speed * dist, V{} + S(1e-12));
    const V fade = simd::vmin(dist * static_cast<S>(1.0 / c_.fade_distance), V{} + S(1));
    cost = cost + (speed > static_cast<S>(c_.min_speed) ? (S(1) - cosine) * fade * static_cast<S>(c_.weight) : V{});
  }

 private:
  StraightLineCostConfig c_;
};

}  // namespace handover
