#pragma once
// Detects the human pushing the object into the gripper (or the gripper touching it) from the robot's
// own signals. The paper learns it (a temporal conv net on F/T and joint signals: LearnedContact,
// controller/learned/learned_contact.h); the other is a threshold on the wrist force (ForceThresholdContact).
#include <string>

#include "controller/common/config_fields.h"
#include "controller/robot/robot_state.h"

namespace handover {

class ContactDetector {
 public:
  virtual ~ContactDetector() = default;
  // Forget the past and take the current signals as contact-free (e.g. when a grasp motion starts).
  virtual void reset(const RobotState& state) = 0;
  // Called every robot period; true while contact is detected.
  virtual bool update(const RobotState& state) = 0;
};

struct ForceThresholdConfig {
  double force_threshold_n = 4.0;  // change of the external force since reset
  int consecutive = 5;             // periods above threshold before it fires (rejects single-sample spikes)
};
inline void fields(ConfigFields& f, ForceThresholdConfig& c) {
  f.field("force_threshold_n", c.force_threshold_n, 0.01, 1000);
  f.field("consecutive", c.consecutive, 1, 1000);
}

// The `contact` section: which detector the Grasp state closes on, and each one's parameters.
struct ContactConfig {
  std::string detector = "learned";    // the paper's net (scenes/models/contact.tcn, `handover train contact`), or threshold
  ForceThresholdConfig threshold;
  double probability = 0.5;            // learned: fires at this contact probability ...
  int learned_consecutive = 3;         // ... in this many evaluations in a row (one every net period; README)
  double learned_blank_s = 0.2;        // ... none counted in this long after the reset (the line's start; README)
};
inline void fields(ConfigFields& f, ContactConfig& c) {
  f.field("detector", c.detector, {"threshold", "learned"});
  fields(f, c.threshold);
  f.field("probability", c.probability, 0.01, 0.99);
  f.field("learned_consecutive", c.learned_consecutive, 1, 100);
  f.field("learned_blank_s", c.learned_blank_s, 0, 5);
}

class ForceThresholdContact final : public ContactDetector {
 public:
  explicit ForceThresholdContact(const ForceThresholdConfig& config = {}) : config_(config) {}
  void reset(const RobotState& state) override {
    baseline_ = state.O_F_ext_hat_K.head<3>();
    above_ = 0;
  }
  bool update(const RobotState& state) override {
    above_ = (state.O_F_ext_hat_K.head<3>() - baseline_).norm() > config_.force_threshold_n ? above_ + 1 : 0;
    return above_ >= config_.consecutive;
  }

 private:
  ForceThresholdConfig config_;
  Eigen::Vector3d baseline_ = Eigen::Vector3d::Zero();
  int above_ = 0;
};

}  // namespace handover
