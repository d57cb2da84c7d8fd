#pragma once
// The learned contact detector's input, as the paper's: the last T samples of 20 signals, joint
// velocities (7), joint efforts (7), the external force (3) and torque (3). The robot is read every
// period (1 kHz); the window takes a sample every `period_s` of robot time, and forgets its samples
// after a gap (the detector is only fed during the Grasp state's line: an old sample is not the past).
#include <array>

#include "controller/robot/robot_state.h"

namespace handover {

constexpr int kContactSignals = 20;

// The 20 signals of one robot state, in the order above.
void contactSignals(const RobotState& state, float* out);

class ContactWindow {
 public:
  static constexpr int kMaxSteps = 16;
  ContactWindow(int steps, double period_s);

  // True when this state became the window's newest sample.
  bool add(const RobotState& state);
  bool full() const { return count_ >= steps_; }
  void clear() { count_ = 0; }
  // Oldest first: steps() x 20 floats, signal-major within a step (step s at out + 20 s).
  void copyTo(float* out) const;
  int steps() const { return steps_; }
  double period() const { return period_; }
  double newestTime() const { return last_time_; }

 private:
  int steps_;
  double period_;
  double last_time_ = -1e9;
  int count_ = 0, head_ = 0;  // samples held; the slot the next sample goes to
  std::array<std::array<float, kContactSignals>, kMaxSteps> ring_{};
};

}  // namespace handover
