#pragma once
// Kinematics of one rollout step for a block of particles: joint state, each collision link's frame and
// bounding sphere, the TCP pose and the TCP Jacobian. Computed once per step and read by every cost term;
// sphere centres are computed per link on request. V is simd::vf (one particle per lane) or double (the
// scalar reference).
#include <array>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "controller/collision/collision_model.h"
#include "controller/common/simd.h"

namespace handover {

template <typename V>
struct Scalar;
template <>
struct Scalar<simd::vf> {
  using type = float;
};
template <>
struct Scalar<double> {
  using type = double;
};

template <typename V>
struct StepKinematics {
  V q[kDof], dq[kDof], ddq[kDof];
  V tcp_p[3];
  V tcp_R[3][3];
  V J[6][kDof];  // rows: linear, angular
  V link_R[CollisionModel::kMaxLinks][3][3], link_p[CollisionModel::kMaxLinks][3];  // collision links' frames
  V bound[CollisionModel::kMaxLinks][3];                                            // their bounding spheres' centres
  // Sphere centres, filled link by link by RolloutKinematics::needSpheres(): most steps cull most links
  // against every obstacle by their bounding spheres, so most centres are never needed. Per-step scratch
  // (each worker owns its StepKinematics), hence mutable behind the terms' const view.
  mutable V sphere[CollisionModel::kMaxSpheres][3];
  mutable std::uint32_t spheres_ready = 0;  // bit per link
  double dt = 0;         // this step's duration
  double time_left = 0;  // from the end of this step to the end of the horizon
  int step = 0;
};

class RolloutKinematics {
 public:
  // Every revolute joint must turn about its local z axis (true of the Panda URDF).
  RolloutKinematics(const KinematicChain& chain, const CollisionModel& collision);

  // Fills `k` from k.q (sphere centres: on request).
  template <typename V>
  void compute(StepKinematics<V>& k) const;
  // Makes k.sphere[first .. first + count) of collision link `link` valid for this step.
  template <typename V>
  void needSpheres(const StepKinematics<V>& k, int link) const {
    if (!(k.spheres_ready & (1u << link))) computeSpheres(k, link);
  }

  // Each collision link's spheres in groups of nearby ones (a link of at most kGroupSize spheres is one
  // group), each group with its own bounding sphere: where a link's bounding sphere reaches an obstacle,
  // a group's often still does not. Groups never change a cost, only which spheres are tested.
  static constexpr int kGroupSize = 6;
  struct Group {
    int first, count;  // into groupSpheres()
  };
  const std::vector<Group>& groups(int link) const { return groups_[link]; }
  const std::vector<int>& groupSpheres() const { return group_spheres_; }
  // Group `g` of `link`: its bounding sphere's centre (link frame of k, valid after needSpheres) and radius.
  template <typename V>
  void groupCentre(const StepKinematics<V>& k, int link, int g, V out[3]) const {
    using S = typename Scalar<V>::type;
    const V(&R)[3][3] = k.link_R[link];
    const V* p = k.link_p[link];
    const S* c = groupData<S>(link, g);
    for (int r = 0; r < 3; ++r) out[r] = p[r] + R[r][0] * c[0] + R[r][1] * c[1] + R[r][2] * c[2];
  }
  template <typename S>
  S groupRadius(int link, int g) const { return groupData<S>(link, g)[3]; }

  // True where the chain has the Panda's structure and the unrolled path runs (same results).
  bool unrolled() const { return panda_; }
  const CollisionModel& collision() const { return collision_; }
  int numSpheres() const { return static_cast<int>(collision_.spheres.size()); }
  template <typename S>
  S radius(int sphere) const { return radii<S>()[sphere]; }
  template <typename S>
  S boundRadius(int link) const { return radii<S>()[CollisionModel::kMaxSpheres + link]; }

 private:
  // The fixed rotations of the Panda's joints are turns of +-90 degrees about x: column swaps, no flops.
  enum class Rotation { kIdentity, kXPlus90, kXMinus90, kGeneral };
  template <typename S>
  struct Frame {
    S R[3][3];
    S p[3];
    bool p_nonzero[3];
    Rotation rotation;
    int joint;           // -1: fixed
    int collision_link;  // -1: none
    S bound_centre[3];   // of the collision link's bounding sphere, in this frame
  };
  template <typename S>
  const std::vector<Frame<S>>& frames() const;
  // Sphere radii, then bounding radii, converted once (not per use in the inner loops).
  template <typename S>
  const S* radii() const {
    if constexpr (std::is_same_v<S, float>) return radii_f_;
    else return radii_d_;
  }
  template <typename V>
  void computeSpheres(const StepKinematics<V>& k, int link) const;
  template <typename V>
  void computeGeneric(StepKinematics<V>& k) const;
  template <typename V, size_t... I>
  void computePanda(StepKinematics<V>& k, std::index_sequence<I...>) const;

  bool panda_ = false;  // the frames have the Panda's structure: the unrolled path

  template <typename S>
  const S* groupData(int link, int g) const {
    const size_t i = 4 * static_cast<size_t>(group_base_[link] + g);
    if constexpr (std::is_same_v<S, float>) return &group_data_f_[i];
    else return &group_data_d_[i];
  }

  CollisionModel collision_;
  std::vector<std::vector<Group>> groups_;  // per link
  std::vector<int> group_spheres_;          // sphere indices, group by group
  std::vector<int> group_base_;             // per link: index of its first group in group_data
  std::vector<float> group_data_f_;         // per group: centre (link frame), radius
  std::vector<double> group_data_d_;
  std::vector<Frame<float>> frames_f_;
  std::vector<Frame<double>> frames_d_;
  float radii_f_[CollisionModel::kMaxSpheres + CollisionModel::kMaxLinks] = {};
  double radii_d_[CollisionModel::kMaxSpheres + CollisionModel::kMaxLinks] = {};
};

}  // namespace handover
