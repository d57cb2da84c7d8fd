#pragma once
// A guess for the sampling MPC: the acceleration sequence that a resolved-rate controller would command
// over the MPC's horizon to move the TCP toward a goal pose (straight at up to `speed`, turning at up to
// `angular_speed`), rolled out kinematically with the plan's own time steps. Evaluated as one more particle,
// it lets the MPC start from rest toward goals that random joint noise alone does not find (a goal with the
// current orientation: every random joint motion turns the TCP, and the rotation cost outweighs the
// position gained).
#include <vector>

#include "controller/common/config_fields.h"
#include "controller/kinematics/kinematic_chain.h"
#include "controller/mpc/mpc_controller.h"

namespace handover {

struct LineProposalConfig {
  double speed = 0.3;            // m/s
  double angular_speed = 0.8;    // rad/s
  double k_position = 2.0;       // 1/s
  double k_rotation = 2.0;       // 1/s
  double k_velocity = 10.0;      // 1/s: acceleration toward the wanted joint velocity
  double damping = 0.05;         // DLS lambda
  double acceleration_fraction = 0.5;  // of ddq_max
};
void fields(ConfigFields& f, LineProposalConfig& c);

// One acceleration per step of `dt`, from (q, dq).
std::vector<Vec7> lineProposal(const KinematicChain& chain, const Vec7& q, const Vec7& dq, const Pose& goal,
                               const std::vector<double>& dt, const LineProposalConfig& config = {});
// The same in joint space toward q_goal (at up to half of each joint's speed limit).
std::vector<Vec7> jointProposal(const JointLimits& limits, const Vec7& q, const Vec7& dq, const Vec7& q_goal,
                                const std::vector<double>& dt, const LineProposalConfig& config = {});

// For MpcController::setProposer: toward the goal-set member nearest the TCP (position plus 0.2 m per rad),
// or toward the joint goal. `chain` must outlive the proposer.
MpcController::Proposer lineProposer(const KinematicChain& chain, std::vector<double> dt, LineProposalConfig config = {});

}  // namespace handover
