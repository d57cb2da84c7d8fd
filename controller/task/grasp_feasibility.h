#pragma once
// Whether the arm can take a grasp at all, whatever moves it there: a configuration inside the joint
// limits whose TCP is at the grasp's standoff (IK from the current configuration, home and a seeded spread
// over the joint ranges), and from it the straight line in to the grasp tracked by IK every `line_step`
// metres, every configuration on the way clear of the environment (a signed distance from each collision
// sphere's centre, minus its radius, at least `clearance`) and of the arm itself (the MPC's self pairs).
// Deterministic. The gripper's fingers carry no spheres: the grasp's own clearance is its source's check.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "controller/collision/collision_model.h"
#include "controller/common/config_fields.h"
#include "controller/kinematics/inverse_kinematics.h"

namespace handover {

struct FeasibilityConfig {
  int random_seeds = 48;        // IK starts spread uniformly over the joint ranges (besides home)
  std::uint64_t seed = 1;
  double line_step = 0.01;      // m between checked configurations on the line in
  double clearance = 0.0;       // m between the robot's spheres and the environment
  double limit_margin = 0.01;   // rad kept from each joint limit
  // A configuration this close to each pose on the way counts as at it: the task takes the standoff within
  // 3 cm and 20 degrees and closes on contact (measured: a cracker box held by its bottom whose exact
  // standoff no IK start reaches was grasped by the MPC, once in two seeds).
  double position_tolerance = 0.02;  // m
  double angle_tolerance_deg = 10;
};
void fields(ConfigFields& f, FeasibilityConfig& c);

// Signed distance (m) from a point in the base frame to the robot's surroundings, negative inside.
using EnvironmentDistance = std::function<double(const Eigen::Vector3d& p_base)>;

struct GraspReach {
  bool feasible = false;
  Vec7 q_standoff = Vec7::Zero(), q_grasp = Vec7::Zero();  // when feasible
  int ik_solutions = 0;  // standoff configurations found inside the limits (clear or not)
  std::string blocked;   // when not: the last obstacle met ("no IK solution", "self collision", ...)
};

class GraspFeasibility {
 public:
  // `chain` and `collision` must outlive this object.
  GraspFeasibility(const KinematicChain& chain, const CollisionModel& collision, const FeasibilityConfig& config = {});

  // The grasp with its standoff `standoff_m` back along the approach axis (0: the pose alone, no line);
  // `q_start` is tried first, then (with `search`) home and the seeds, until one start succeeds.
  GraspReach check(const Pose& T_base_grasp, double standoff_m, const EnvironmentDistance& environment,
                   const Vec7& q_start, bool search = true) const {
    return check(T_base_grasp, standoff_m, environment, environment, q_start, search);
  }
  // The same with the line in (after the standoff) checked against `line_environment`.
  GraspReach check(const Pose& T_base_grasp, double standoff_m, const EnvironmentDistance& environment,
                   const EnvironmentDistance& line_environment, const Vec7& q_start, bool search = true) const;
  // The standoff configuration of every start (q_start, home, the seeds) that passes, for choosing among them.
  std::vector<Vec7> clearStandoffs(const Pose& T_base_grasp, double standoff_m, const EnvironmentDistance& environment,
                                   const EnvironmentDistance& line_environment, const Vec7& q_start) const;
  // Where the configuration is blocked: empty when clear.
  std::string collision(const Vec7& q, const EnvironmentDistance& environment) const;

 private:
  std::vector<Vec7> starts(const Vec7& q_start, bool search) const;
  bool fromStart(const Vec7& seed, const Pose& T_grasp, double standoff_m, const EnvironmentDistance& environment,
                 const EnvironmentDistance& line_environment, GraspReach& out) const;

  const KinematicChain& chain_;
  const CollisionModel& collision_;
  FeasibilityConfig config_;
  IkOptions ik_;
  std::vector<Vec7> seeds_;
};

}  // namespace handover
