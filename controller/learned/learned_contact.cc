#include "controller/learned/learned_contact.h"

#include <cmath>
#include <stdexcept>

#include "controller/common/input_error.h"

namespace handover {

TemporalConvNet LearnedContact::loadNet(const std::string& path) {
  TemporalConvNet net = TemporalConvNet::load(path, "contact");
  if (net.signals() != kContactSignals)
    throw InputError(path, "signals", std::to_string(net.signals()) + " signals, the detector gives " + std::to_string(kContactSignals));
  if (net.window() > ContactWindow::kMaxSteps) throw InputError(path, "window", "longer than " + std::to_string(ContactWindow::kMaxSteps));
  return net;
}

LearnedContact::LearnedContact(TemporalConvNet net, double probability, int consecutive, double blank_s)
    : net_(std::move(net)), window_(net_.window(), net_.period()), threshold_(probability), consecutive_(consecutive),
      blank_s_(blank_s),
      x_(net_.window() * kContactSignals, 1) {
  if (consecutive < 1) throw std::invalid_argument("LearnedContact: consecutive must be at least 1");
}

bool LearnedContact::update(const RobotState& state) {
  if (window_.add(state)) {
    if (window_.full()) {
      window_.copyTo(x_.data());
      net_.forward(x_, logit_, work_);
      probability_ = 1 / (1 + std::exp(-double(logit_[0])));
      above_ = probability_ >= threshold_ && state.time >= armed_at_ ? above_ + 1 : 0;
    } else {
      probability_ = 0;
      above_ = 0;
    }
  }
  return above_ >= consecutive_;
}

std::string shippedContactModel(const std::string& scenes_dir) { return scenes_dir + "/models/contact.tcn"; }

}  // namespace handover
