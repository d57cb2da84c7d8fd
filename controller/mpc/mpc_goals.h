#pragma once
// What the MPC is asked to do and to avoid. Any of it may change between MPC steps.
#include <optional>
#include <vector>

#include "controller/collision/obstacles.h"
#include "controller/common/types.h"
#include "controller/geometry/primitive_distance.h"

namespace handover {

struct MpcGoals {
  std::vector<Pose> tcp_goals;            // TCP goal set in the base frame (one pose: a single goal)
  std::optional<Vec7> q_goal;             // joint-space goal (Drop, going home)
  std::optional<HandObstacle> hand;       // the human hand
  std::optional<Eigen::Vector3d> camera;  // camera origin: the occlusion capsule runs from it to the hand
  std::optional<BoxObstacle> table;
  double held_radius = -1;                // m around the TCP kept from the table: a held object (-1: none)
};

// The goals flattened to fixed-size arrays of the rollout's scalar type, prepared once per iteration,
// with what the cost terms derive from them (segments, bounds): derived once, not per rollout step.
template <typename S>
struct PreparedGoals {
  static constexpr int kMaxGoals = 64;
  int num_tcp_goals = 0;
  S goal_R[kMaxGoals][3][3];
  S goal_p[kMaxGoals][3];
  bool has_q_goal = false;
  S q_goal[kDof];
  bool has_hand = false;
  S hand_c[3], hand_r = 0;  // the palm sphere
  int num_hand_capsules = 0;
  S hand_a[HandObstacle::kMaxCapsules][3], hand_b[HandObstacle::kMaxCapsules][3], hand_cap_r[HandObstacle::kMaxCapsules];
  geometry::Segment<S> hand_segment[HandObstacle::kMaxCapsules];  // hand_a to hand_b
  S hand_bound_c[3], hand_bound_r = 0;  // a sphere holding the palm sphere and every capsule
  bool has_camera = false;
  S camera[3];
  geometry::Segment<S> camera_to_hand;  // the occlusion capsule's axis (with a camera and a hand)
  bool has_table = false;
  S table_c[3], table_h[3];
  S held_radius = S(-1);

  void prepare(const MpcGoals& g);

 private:
  void prepareHandBound();
};

}  // namespace handover
