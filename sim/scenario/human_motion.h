#pragma once
// The scripted human's palm trajectory: approach from rest with a minimum-jerk profile, hold with tremor,
// rotate the object about its standing axis, push toward the gripper, withdraw or retreat after letting
// go. A pure function of time and of the triggers it has been given, so it is replayable and testable.
#include <array>

#include "sim/scenario/scenario.h"

namespace handover {

// Minimum-jerk position profile on [0, 1]: 10 s^3 - 15 s^4 + 6 s^5, clamped outside.
double minimumJerk(double tau);

class HumanMotion {
 public:
  explicit HumanMotion(const Scenario& scenario);

  Pose T_world_palm(double t) const;
  // Time the hand reaches the handover pose (end of the approach).
  double handoverPoseTime() const { return s_.approach_start_s + s_.approach_duration_s; }

  // Triggers; each acts once, later calls are ignored.
  void startRotation(double t);
  void startPush(double t, const Eigen::Vector3d& direction_world);
  // After letting go: back to rest after the scenario's delay. `away_from_robot` (horizontal, from the
  // gripper toward the hand; zero: unknown) is where the hand also steps aside while it backs off.
  void startRetreat(double t, const Eigen::Vector3d& away_from_robot = Eigen::Vector3d::Zero());

  bool rotationStarted() const { return rotation_start_ >= 0; }
  bool pushStarted() const { return push_start_ >= 0; }
  double rotationStart() const { return rotation_start_; }
  const Eigen::Vector3d& rotationAxis() const { return axis_world_; }

 private:
  static double progress(double t, double start, double duration) {
    return start < 0 ? 0.0 : minimumJerk((t - start) / duration);
  }

  const Scenario& s_;
  Eigen::Vector3d p_palm_object_;  // object origin in the palm frame
  Eigen::Vector3d axis_world_;     // the object's standing axis at the handover pose
  Eigen::Vector3d toward_body_;    // horizontal, from the robot toward the human
  std::array<Eigen::Vector3d, 4> tremor_phase_;  // per frequency, per axis
  double rotation_start_ = -1, push_start_ = -1, retreat_start_ = -1;
  Eigen::Vector3d push_direction_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d back_off_ = Eigen::Vector3d::Zero();  // the retreat's first leg, from the handover pose
};

}  // namespace handover
