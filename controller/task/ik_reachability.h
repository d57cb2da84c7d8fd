#pragma once
// The paper's grasp reachability (section "Grasp Reachability Model"), computed by IK: the best over
// several IK solutions of the joint-limit-weighted manipulability, or, with no IK solution, minus the
// twist distance from the closest pose reached to the target.
//
// The paper writes |J^T W J|, which for the 7-DoF Panda is a 7x7 matrix of rank 6 (always zero). We use
// Yoshikawa's form on the 6x6 side, sqrt(det(J W J^T)), with W from Chan and Dubey's joint-limit
// performance criterion: W_ii = 1 / sqrt(1 + |P(theta_i)|),
// P = (max - min)^2 (2 theta - max - min) / (4 (max - theta)^2 (theta - min)^2).
#include <vector>

#include "controller/kinematics/inverse_kinematics.h"
#include "controller/task/reachability.h"

namespace handover {

// The joint-limit weights W_ii at q.
Vec7 jointLimitWeights(const JointLimits& limits, const Vec7& q);
// sqrt(det(J W J^T)) at q.
double weightedManipulability(const KinematicChain& chain, const Vec7& q);

class IkReachability final : public ReachabilityModel {
 public:
  // IK starts from each seed (redundancy: different elbow and wrist solutions); the chain must outlive this.
  IkReachability(const KinematicChain& chain, std::vector<Vec7> seeds, IkOptions options = {});
  double score(const Pose& T_base_tcp) const override;

 private:
  const KinematicChain& chain_;
  std::vector<Vec7> seeds_;
  IkOptions options_;
};

// Seeds spread over the Panda's elbow and wrist: home, and home with joint 1 toward the target (added
// per call), joint 7 turned by +-pi/2.
std::vector<Vec7> defaultIkSeeds();

}  // namespace handover
