#pragma once
// The paper's learned contact detector: its temporal conv net on the window of the robot's last samples
// (contact_window.h), run on every new sample; fires while the contact probability is at least the
// configured one in `consecutive` evaluations in a row (the threshold detector's guard against a single
// spike, counted in net periods), none of them in the first `blank_s` after a reset (the Grasp line's
// start, where the arm's deceleration from its approach read as contact: README). It needs a full window
// after being fed again (the Grasp state feeds it only on its line).
#include <string>
#include <vector>

#include "controller/learned/contact_window.h"
#include "controller/learned/temporal_conv_net.h"
#include "controller/task/contact_detector.h"

namespace handover {

class LearnedContact final : public ContactDetector {
 public:
  // InputError naming the file for a missing, malformed, truncated or wrong-shaped model (20 signals).
  static TemporalConvNet loadNet(const std::string& path);
  LearnedContact(TemporalConvNet net, double probability, int consecutive = 1, double blank_s = 0);

  // The window is kept: the signals before the line are as much the past as any (a gap clears it).
  void reset(const RobotState& state) override {
    above_ = 0;
    armed_at_ = state.time + blank_s_;
  }
  bool update(const RobotState& state) override;
  double lastProbability() const { return probability_; }

 private:
  TemporalConvNet net_;
  ContactWindow window_;
  double threshold_;
  int consecutive_;
  double blank_s_;
  double armed_at_ = -1e9;
  int above_ = 0;  // evaluations in a row at or above threshold_ (it fires from consecutive_ on)
  double probability_ = 0;
  TemporalConvNet::Matrix x_;
  TemporalConvNet::Vector logit_;
  std::vector<TemporalConvNet::Matrix> work_;
};

// The shipped model: models/contact.tcn under the scenes folder.
std::string shippedContactModel(const std::string& scenes_dir);

}  // namespace handover
