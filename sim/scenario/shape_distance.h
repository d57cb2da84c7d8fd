#pragma once
// Distances from points to a posed object (its parts) and to the posed human hand (its primitives).
#include <cstdint>
#include <vector>

#include "sim/scenario/hand_model.h"
#include "sim/scenario/object_spec.h"

namespace handover {

// Smallest signed distance from p (world) to any part of the object at T_world_object.
double objectDistance(const ObjectSpec& object, const Pose& T_world_object, const Eigen::Vector3d& p);
// objectDistance(object, T_world_object, p) < d, faster for mesh objects (most points are far from most
// pieces, and proved so by one face plane).
bool objectWithin(const ObjectSpec& object, const Pose& T_world_object, const Eigen::Vector3d& p, double d);
// Smallest signed distance from p (world) to the hand primitives posed at T_world_palm.
double handDistance(const std::vector<HandPrimitive>& hand, const Pose& T_world_palm, const Eigen::Vector3d& p);

// The posed hand with a bounding sphere per primitive: "is this point within d of the hand?" for many
// points (the oracle's grasp filter: every gripper point of every grasp, five times a second) computes
// the exact distance only to the primitives whose sphere comes within d.
class PosedHand {
 public:
  explicit PosedHand(std::vector<HandPrimitive> primitives);
  // p in the palm frame; the same answer as handDistance(...) < d.
  bool within(const Eigen::Vector3d& p_palm, double d) const { return within(p_palm, d, kAll); }
  // The primitives that may come within d of some point of the ball (centre, radius) in the palm frame,
  // as a bit mask: 0 when no point of the ball can be within d of the hand. Points of that ball get the
  // same answer from within(p, d, mask) as from within(p, d), testing only those primitives.
  uint64_t near(const Eigen::Vector3d& centre_palm, double radius, double d) const;
  bool within(const Eigen::Vector3d& p_palm, double d, uint64_t mask) const;
  static constexpr uint64_t kAll = ~uint64_t{0};
  const std::vector<HandPrimitive>& primitives() const { return primitives_; }

 private:
  std::vector<HandPrimitive> primitives_;
  std::vector<Eigen::Vector4d> bounds_;  // centre (palm frame), radius
  Eigen::Vector4d whole_ = Eigen::Vector4d::Zero();  // one sphere around all of them
};

}  // namespace handover
