#pragma once
// HandoverSim's success rule (Chao et al. 2022): after the human released the object, both gripper
// fingers touch it and the TCP is within goal_radius_m of the goal, held without a break for goal_hold_s.
#include <Eigen/Core>

#include "benchmarks/harness/episode_config.h"

namespace handover {

class HandoverSimSuccess {
 public:
  HandoverSimSuccess(const HandoverSimConfig& c, const Eigen::Vector3d& goal) : c_(c), goal_(goal) {}

  // Once per physics step, at time t; true from the step the condition has held goal_hold_s.
  bool update(double t, bool released, bool both_fingers, const Eigen::Vector3d& tcp) {
    const bool holds = released && both_fingers && (tcp - goal_).norm() <= c_.goal_radius_m;
    if (!holds) {
      since_ = -1;
      return false;
    }
    if (since_ < 0) since_ = t;
    return t - since_ >= c_.goal_hold_s - 1e-9;
  }

 private:
  HandoverSimConfig c_;
  Eigen::Vector3d goal_;
  double since_ = -1;  // when the condition began to hold; -1 while it does not
};

}  // namespace handover
