#pragma once
// The TCP's distances to the i-th TCP goal, per particle lane, as the goal costs measure them:
// ||I - R_g^T R||_F = sqrt(6 - 2 trace(R_g^T R)) in rotation, the Euclidean distance in position.
#include "controller/geometry/primitive_distance.h"
#include "controller/mpc/cost_term.h"

namespace handover {

template <typename V, typename S>
inline V goalRotationDistance(const StepKinematics<V>& k, const PreparedGoals<S>& g, int i) {
  V trace = V{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) trace = trace + k.tcp_R[r][c] * g.goal_R[i][r][c];
  return simd::vsqrt(simd::vmax(S(6) - S(2) * trace, V{}));
}

template <typename V, typename S>
inline V goalPositionDistance(const StepKinematics<V>& k, const PreparedGoals<S>& g, int i) {
  return geometry::norm3(k.tcp_p[0] - g.goal_p[i][0], k.tcp_p[1] - g.goal_p[i][1], k.tcp_p[2] - g.goal_p[i][2]);
}

}  // namespace handover
