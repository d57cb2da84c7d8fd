#pragma once
// A handover scenario (scenes/scenarios/*.yaml): which object, how and where the human holds it, and what
// the human does. Loading resolves names against scenes/ and checks that the human can do it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "controller/common/types.h"
#include "sim/scenario/hand_model.h"
#include "sim/scenario/human_body.h"
#include "sim/scenario/object_spec.h"

namespace handover {

struct Scenario {
  std::string source;  // file path, for errors
  std::string name;    // file stem
  std::string description;
  // Of the texts of this file, its object, the hand model and the human body: the same fingerprint, the
  // same scripted human (fingerprint.h).
  std::uint64_t fingerprint = 0;

  ObjectSpec object;
  std::string holding;   // a name in object.holdings
  std::string location;  // empty when hand_position was given
  HandModel hand;
  HumanBody body;

  // The handover pose: palm centre and orientation in the base frame.
  Eigen::Vector3d hand_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_world_palm = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rest_position = Eigen::Vector3d::Zero();

  double approach_start_s = 0.0;     // the hand leaves the rest pose
  double approach_duration_s = 1.5;  // minimum-jerk, rest to handover pose
  double rotate_deg = 0.0;           // about the object's standing axis, once the robot starts moving
  double rotate_duration_s = 1.0;
  double robot_moving_speed = 0.05;  // rad/s: a joint faster than this means the robot started moving
  double tremor_m = 0.0015;          // peak hand tremor per axis while holding
  double push_distance_m = 0.0;      // > 0: push toward the gripper on first robot-object contact
  double push_duration_s = 0.3;
  std::optional<double> withdraw_at_s;  // the hand pulls back to rest (failure tests)
  std::optional<double> let_go_at_s;    // the human lets go at this time, whatever the robot does (failure tests)
  double withdraw_duration_s = 1.0;
  double retreat_delay_s = 0.3;      // after letting go, the hand returns to rest
  double retreat_duration_s = 1.0;
  double retreat_clearance_m = 0.08;  // backed off along the palm normal before heading to rest
  double retreat_aside_m = 0.05;      // and meanwhile aside, horizontally away from the gripper
  double release_contact_s = 0.1;    // both fingers on the object this long, then the human lets go
  uint64_t seed = 1;

  const HoldingWay& holdingWay() const { return *object.findHolding(holding); }
  Pose T_world_palm() const;    // at the handover pose
  // Throws InputError (this file, the key) for a scripted time at or after `time_limit_s`: the episode
  // would end before it, and the robot be scored for the scenario's mistake.
  void checkTimesWithin(double time_limit_s) const;
  Pose T_world_object() const;  // at the handover pose
};

// Loads and checks a scenario; InputError (file, key, reason) for unknown keys, objects, holding ways,
// locations, and for poses the human cannot reach or that put the object or hand into the table.
Scenario loadScenario(const std::string& path, const std::string& scenes_dir);
// The same from YAML text; `source` names it in errors.
Scenario loadScenarioText(const std::string& yaml, const std::string& source, const std::string& scenes_dir);

}  // namespace handover
