#include "controller/learned/contact_window.h"

#include <algorithm>
#include <stdexcept>

namespace handover {

void contactSignals(const RobotState& s, float* out) {
  for (int i = 0; i < 7; ++i) out[i] = static_cast<float>(s.dq[i]);
  for (int i = 0; i < 7; ++i) out[7 + i] = static_cast<float>(s.tau_J[i]);
  for (int i = 0; i < 6; ++i) out[14 + i] = static_cast<float>(s.O_F_ext_hat_K[i]);
}

ContactWindow::ContactWindow(int steps, double period_s) : steps_(steps), period_(period_s) {
  if (steps < 1 || steps > kMaxSteps) throw std::invalid_argument("ContactWindow: steps out of range");
  if (!(period_s > 0)) throw std::invalid_argument("ContactWindow: period must be positive");
}

bool ContactWindow::add(const RobotState& state) {
  // Half a robot period of slack so that a 10 ms period on a 1 ms clock samples every 10th state.
  const double slack = 5e-4;
  if (state.time < last_time_ + period_ - slack) return false;
  if (state.time > last_time_ + 1.5 * period_ + slack) count_ = 0;  // a gap: start over
  contactSignals(state, ring_[head_].data());
  head_ = (head_ + 1) % steps_;
  count_ = std::min(count_ + 1, steps_);
  last_time_ = state.time;
  return true;
}

void ContactWindow::copyTo(float* out) const {
  // The oldest sample sits where the next one will go once the ring is full.
  for (int s = 0; s < steps_; ++s) {
    const auto& sample = ring_[(head_ + s) % steps_];
    std::copy(sample.begin(), sample.end(), out + kContactSignals * s);
  }
}

}  // namespace handover
