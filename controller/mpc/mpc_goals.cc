#include "controller/mpc/mpc_goals.h"

#include <algorithm>
#include <cmath>

#include <stdexcept>

namespace handover {

template <typename S>
void PreparedGoals<S>::prepare(const MpcGoals& g) {
  if (static_cast<int>(g.tcp_goals.size()) > kMaxGoals) throw std::invalid_argument("MpcGoals: more than 64 TCP goals");
  num_tcp_goals = static_cast<int>(g.tcp_goals.size());
  for (int i = 0; i < num_tcp_goals; ++i)
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) goal_R[i][r][c] = static_cast<S>(g.tcp_goals[i].linear()(r, c));
      goal_p[i][r] = static_cast<S>(g.tcp_goals[i].translation()[r]);
    }
  has_q_goal = g.q_goal.has_value();
  if (has_q_goal)
    for (int j = 0; j < kDof; ++j) q_goal[j] = static_cast<S>((*g.q_goal)[j]);
  has_hand = g.hand.has_value();
  if (has_hand) {
    for (int r = 0; r < 3; ++r) hand_c[r] = static_cast<S>(g.hand->centre[r]);
    hand_r = static_cast<S>(g.hand->radius);
    num_hand_capsules = g.hand->num_capsules;
    for (int i = 0; i < num_hand_capsules; ++i) {
      const CapsuleObstacle& c = g.hand->capsules[i];
      for (int r = 0; r < 3; ++r) {
        hand_a[i][r] = static_cast<S>(c.a[r]);
        hand_b[i][r] = static_cast<S>(c.b[r]);
      }
      hand_cap_r[i] = static_cast<S>(c.radius);
    }
    prepareHandBound();
  } else {
    num_hand_capsules = 0;
  }
  has_camera = g.camera.has_value();
  if (has_camera)
    for (int r = 0; r < 3; ++r) camera[r] = static_cast<S>((*g.camera)[r]);
  if (has_camera && has_hand) camera_to_hand = geometry::Segment<S>(camera, hand_c);
  held_radius = static_cast<S>(g.held_radius);
  has_table = g.table.has_value();
  if (has_table)
    for (int r = 0; r < 3; ++r) {
      table_c[r] = static_cast<S>(g.table->centre[r]);
      table_h[r] = static_cast<S>(g.table->half_extents[r]);
    }
}

// Centred on the mean of the palm centre and the capsules' middles; the radius reaches every part's far
// side, widened against float rounding of the centre.
template <typename S>
void PreparedGoals<S>::prepareHandBound() {
  S sum[3] = {hand_c[0], hand_c[1], hand_c[2]};
  for (int i = 0; i < num_hand_capsules; ++i) {
    hand_segment[i] = geometry::Segment<S>(hand_a[i], hand_b[i]);
    for (int r = 0; r < 3; ++r) sum[r] += S(0.5) * (hand_a[i][r] + hand_b[i][r]);
  }
  for (int r = 0; r < 3; ++r) hand_bound_c[r] = sum[r] / S(1 + num_hand_capsules);
  hand_bound_r = S(0);
  auto reach = [&](const S* q, S radius) {
    const S dx = q[0] - hand_bound_c[0], dy = q[1] - hand_bound_c[1], dz = q[2] - hand_bound_c[2];
    hand_bound_r = std::max(hand_bound_r, std::sqrt(dx * dx + dy * dy + dz * dz) + radius);
  };
  reach(hand_c, hand_r);
  for (int i = 0; i < num_hand_capsules; ++i) {
    reach(hand_a[i], hand_cap_r[i]);
    reach(hand_b[i], hand_cap_r[i]);
  }
  hand_bound_r *= S(1.00001);
}

template struct PreparedGoals<float>;
template struct PreparedGoals<double>;

}  // namespace handover
