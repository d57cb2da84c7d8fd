#pragma once
// Kinematics of one rollout step for a block of particles: joint state, every collision sphere's centre,
// each link's bounding sphere, the TCP pose and the TCP Jacobian. Computed once per step and read by every
// cost term. V is simd::vf (one particle per lane) or double (the scalar reference).
#include <array>

#include "controller/mpc/collision_model.h"
#include "controller/mpc/simd.h"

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
  V sphere[CollisionModel::kMaxSpheres][3];
  V bound[CollisionModel::kMaxLinks][3];
  double dt = 0;         // this step's duration
  double time_left = 0;  // from the end of this step to the end of the horizon
  int step = 0;
};

class RolloutKinematics {
 public:
  // Every revolute joint must turn about its local z axis (true of the Panda URDF).
  RolloutKinematics(const KinematicChain& chain, const CollisionModel& collision);

  // Fills everything in `k` from k.q.
  template <typename V>
  void compute(StepKinematics<V>& k) const;

  const CollisionModel& collision() const { return collision_; }
  int numSpheres() const { return static_cast<int>(collision_.spheres.size()); }
  template <typename S>
  S radius(int sphere) const { return static_cast<S>(collision_.spheres[sphere][3]); }
  template <typename S>
  S boundRadius(int link) const { return static_cast<S>(collision_.links[link].bound_radius); }

 private:
  template <typename S>
  struct Frame {
    S R[3][3];
    S p[3];
    bool identity_R;
    int joint;           // -1: fixed
    int collision_link;  // -1: none
  };
  template <typename S>
  const std::vector<Frame<S>>& frames() const;

  CollisionModel collision_;
  std::vector<Frame<float>> frames_f_;
  std::vector<Frame<double>> frames_d_;
};

}  // namespace handover
