#pragma once
// Penetration of the robot's spheres into an obstacle, summed: weight * sum max(0, r_i - distance_i).
// Signed distances are positive inside. Each link's bounding sphere is tested first: where no particle
// of the block can touch the obstacle with that link, its spheres are skipped; then the same with the
// bounding sphere of each group of nearby spheres on a link with many (RolloutKinematics::groups).
#include <cstdint>

#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"
#include "controller/geometry/primitive_distance.h"

namespace handover {

struct ObstacleCostConfig {
  double weight = 5000.0;  // the paper's constraint weight
  double margin = 0.0;     // m added to every robot sphere
  // >= 0: the TCP point too, as a sphere of this radius (m). The fingers carry no collision spheres, and
  // the TCP sits 5 cm beyond the hand's.
  double tcp_radius = -1.0;
};
inline void fields(ConfigFields& f, ObstacleCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
  f.field("margin", c.margin, 0, 1);
  f.field("tcp_radius", c.tcp_radius, -1, 1);
}

// Shape provides active(g); params(g): its parameters for this iteration as scalars (derived ones computed
// once per call, held in registers); near2(p, P): the squared distance from a point to the shape's core
// (point, segment, box) and size(P) its radius around that core, for the culling tests; distance(p, P)
// the signed distance to its surface; narrow(P, c, reach) the parameters with only the parts a sphere of
// that centre and radius may reach (a shape of one part returns P) and none(P) whether no part is left;
// cullSize(P) the radius around cull2's core that holds the whole shape.
template <typename Shape>
class SphereObstacleCost final : public CostTermT<SphereObstacleCost<Shape>> {
 public:
  SphereObstacleCost(std::string name, const RolloutKinematics& kin, const ObstacleCostConfig& c, Shape shape = {})
      : CostTermT<SphereObstacleCost<Shape>>(std::move(name)), kin_(kin), c_(c), shape_(shape) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>& g, V& cost) const {
    if (!shape_.active(g)) return;
    const auto P = shape_.params(g);
    const S margin = static_cast<S>(c_.margin);
    V sum = V{};
    const CollisionModel& cm = kin_.collision();
    const int links = static_cast<int>(cm.links.size());
    // Every link's bounding sphere first, by Shape::cull2 (at most near2, cheaper), with one branch for
    // all of them: most steps no link is near, and the tests overlap. On squared distances (no square
    // root: this runs for every link and step); radii widened by 1e-5 against rounding.
    std::uint32_t near_links = 0;
    const S cull_size = Shape::cullSize(P);
    for (int l = 0; l < links; ++l) {
      const S bound = (kin_.boundRadius<S>(l) + margin + cull_size) * S(1.00001);
      near_links |= static_cast<std::uint32_t>(simd::anyPositive(bound * bound - Shape::cull2(k.bound[l], P))) << l;
    }
    for (int l = 0; near_links != 0 && l < links; ++l) {
      if (!(near_links & (1u << l))) continue;
      // Only the shape's parts this link's bounding sphere reaches (Shape::narrow): those it drops are
      // farther than reach from every sphere of the link, so they change no cost.
      const auto Pl = Shape::narrow(P, k.bound[l], kin_.boundRadius<S>(l) + margin);
      if (Shape::none(Pl)) continue;
      const S size_l = Shape::size(Pl);
      kin_.needSpheres(k, l);
      const auto& groups = kin_.groups(l);
      for (int gi = 0; gi < static_cast<int>(groups.size()); ++gi) {
        if (groups.size() > 1) {
          V centre[3];
          kin_.groupCentre(k, l, gi, centre);
          const S reach = kin_.groupRadius<S>(l, gi) + margin + size_l;
          if (!simd::anyPositive(reach * reach - Shape::near2(centre, Pl))) continue;
        }
        for (int i = groups[gi].first; i < groups[gi].first + groups[gi].count; ++i) {
          const int s = kin_.groupSpheres()[i];
          const S reach = kin_.radius<S>(s) + margin;
          sum = sum + simd::vmax(reach - Shape::distance(k.sphere[s], Pl), V{});
        }
      }
    }
    // The TCP point: the fingers carry no spheres, and a held object hangs from it (Shape::held).
    const S tcp_radius = std::max(static_cast<S>(c_.tcp_radius), Shape::held(g));
    if (tcp_radius >= 0) sum = sum + simd::vmax(tcp_radius + margin - Shape::distance(k.tcp_p, P), V{});
    cost = cost + sum * static_cast<S>(c_.weight);
  }

 private:
  const RolloutKinematics& kin_;
  ObstacleCostConfig c_;
  Shape shape_;
};

// Shapes of one part: nothing to narrow, and the radius around the core holds all of it.
template <typename Shape>
struct OnePart {
  template <typename V, typename S, typename P>
  static const P& narrow(const P& params, const V*, S) { return params; }
  template <typename P>
  static auto cullSize(const P& params) { return Shape::size(params); }
  template <typename P>
  static bool none(const P&) { return false; }
};

struct TableShape : OnePart<TableShape> {
  template <typename S>
  struct Params {
    S c[3], h[3];
  };
  template <typename S>
  bool active(const PreparedGoals<S>& g) const { return g.has_table; }
  template <typename S>
  Params<S> params(const PreparedGoals<S>& g) const {
    return {{g.table_c[0], g.table_c[1], g.table_c[2]}, {g.table_h[0], g.table_h[1], g.table_h[2]}};
  }
  template <typename S>
  static S size(const Params<S>&) { return S(0); }
  // A held object keeps this far (m) from the table around the TCP (negative: nothing held).
  template <typename S>
  static S held(const PreparedGoals<S>& g) { return g.held_radius; }
  template <typename V, typename S>
  static V near2(const V p[3], const Params<S>& P) { return geometry::boxOutsideDistance2(p, P.c, P.h); }
  // Only the height over (or under) the top: never more than the distance, and the arm is above the
  // table's middle almost always.
  template <typename V, typename S>
  static V cull2(const V p[3], const Params<S>& P) {
    const V oz = simd::vmax(simd::vabs(p[2] - P.c[2]) - P.h[2], V{});
    return oz * oz;
  }
  template <typename V, typename S>
  static V distance(const V p[3], const Params<S>& P) { return geometry::boxDistance(p, P.c, P.h); }
};

// The hand: the palm sphere and the capsules over the fingers, the thumb and the forearm (HandObstacle).
// Culling tests each link against a sphere holding the whole hand, then (narrow) only the parts the link
// reaches; the cost is the exact distance to the nearest part's surface.
struct HandShape {
  template <typename S>
  struct Params {
    S c[3], r;
    bool sphere;  // the palm sphere is a part (narrow may drop it)
    int n;
    geometry::Segment<S> capsule[HandObstacle::kMaxCapsules];
    S capsule_r[HandObstacle::kMaxCapsules];
    S largest;
    S bound_c[3], bound_r;  // a sphere holding every part: one test per link first
  };
  template <typename S>
  bool active(const PreparedGoals<S>& g) const { return g.has_hand; }
  template <typename S>
  Params<S> params(const PreparedGoals<S>& g) const {
    Params<S> P{{g.hand_c[0], g.hand_c[1], g.hand_c[2]}, g.hand_r, true, g.num_hand_capsules, {}, {}, g.hand_r,
                {g.hand_bound_c[0], g.hand_bound_c[1], g.hand_bound_c[2]}, g.hand_bound_r};
    for (int i = 0; i < P.n; ++i) {
      P.capsule[i] = g.hand_segment[i];
      P.capsule_r[i] = g.hand_cap_r[i];
      P.largest = std::max(P.largest, P.capsule_r[i]);
    }
    return P;
  }
  template <typename V, typename S>
  static V sphere2(const V p[3], const Params<S>& P) {
    const V dx = p[0] - P.c[0], dy = p[1] - P.c[1], dz = p[2] - P.c[2];
    return dx * dx + dy * dy + dz * dz;
  }
  template <typename V, typename S>
  static Params<S> narrow(const Params<S>& P, const V c[3], S reach) {
    Params<S> Q = P;
    Q.n = 0;
    Q.largest = S(0);
    auto near = [&](const V& d2, S r) {
      const S b = (reach + r) * S(1.00001);
      return simd::anyPositive(b * b - d2);
    };
    Q.sphere = P.sphere && near(sphere2(c, P), P.r);
    if (Q.sphere) Q.largest = P.r;
    for (int i = 0; i < P.n; ++i)
      if (near(P.capsule[i].distance2(c), P.capsule_r[i])) {
        Q.capsule[Q.n] = P.capsule[i];
        Q.capsule_r[Q.n++] = P.capsule_r[i];
        Q.largest = std::max(Q.largest, P.capsule_r[i]);
      }
    return Q;
  }
  template <typename S>
  static bool none(const Params<S>& P) { return !P.sphere && P.n == 0; }
  template <typename S>
  static S size(const Params<S>& P) { return P.largest; }
  template <typename S>
  static S held(const PreparedGoals<S>&) { return S(-1); }
  // The nearest part's core (for culling, against the largest radius).
  template <typename V, typename S>
  static V near2(const V p[3], const Params<S>& P) {
    V d2 = P.sphere ? sphere2(p, P) : V{} + S(1e30);
    for (int i = 0; i < P.n; ++i) d2 = simd::vmin(d2, P.capsule[i].distance2(p));
    return d2;
  }
  // The links against the bounding sphere of the whole hand; narrow then tests the parts.
  template <typename V, typename S>
  static V cull2(const V p[3], const Params<S>& P) {
    const V dx = p[0] - P.bound_c[0], dy = p[1] - P.bound_c[1], dz = p[2] - P.bound_c[2];
    return dx * dx + dy * dy + dz * dz;
  }
  template <typename S>
  static S cullSize(const Params<S>& P) { return P.bound_r; }
  template <typename V, typename S>
  static V distance(const V p[3], const Params<S>& P) {
    V d = P.sphere ? simd::vsqrt(sphere2(p, P)) - P.r : V{} + S(1e30);
    for (int i = 0; i < P.n; ++i) d = simd::vmin(d, simd::vsqrt(P.capsule[i].distance2(p)) - P.capsule_r[i]);
    return d;
  }
};

// The capsule from the camera to the hand centre: the robot must not come between them.
struct OcclusionShape : OnePart<OcclusionShape> {
  double radius = 0.05;  // m, of the capsule
  template <typename S>
  struct Params {
    geometry::Segment<S> segment;
    S radius;
  };
  template <typename S>
  bool active(const PreparedGoals<S>& g) const { return g.has_camera && g.has_hand; }
  template <typename S>
  Params<S> params(const PreparedGoals<S>& g) const {
    return {g.camera_to_hand, static_cast<S>(radius)};
  }
  template <typename S>
  static S size(const Params<S>& P) { return P.radius; }
  template <typename S>
  static S held(const PreparedGoals<S>&) { return S(-1); }
  template <typename V, typename S>
  static V near2(const V p[3], const Params<S>& P) { return P.segment.distance2(p); }
  // The distance to the segment's line: no clamping, and never more than to the segment.
  template <typename V, typename S>
  static V cull2(const V p[3], const Params<S>& P) { return P.segment.lineDistance2(p); }
  template <typename V, typename S>
  static V distance(const V p[3], const Params<S>& P) { return simd::vsqrt(near2(p, P)) - P.radius; }
};

}  // namespace handover
