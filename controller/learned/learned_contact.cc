#include "controller/learned/learned_contact.h"

#include <cmath>

#include "controller/common/input_error.h"

namespace handover {

TemporalConvNet LearnedContact::loadNet(const std::string& path) {
  TemporalConvNet net = TemporalConvNet::load(path, "contact");
  if (net.signals() != kContactSignals)
    throw InputError(path, "signals", std::to_string(net.signals()) + " signals, the detector gives " + std::to_string(kContactSignals));
  if (net.window() > ContactWindow::kMaxSteps) throw InputError(path, "window", "longer than " + std::to_string(ContactWindow::kMaxSteps));
  return net;
}

LearnedContact::LearnedContact(TemporalConvNet net, double probability)
    : net_(std::move(net)), window_(net_.window(), net_.period()), threshold_(probability),
      x_(net_.window() * kContactSignals, 1) {}

bool LearnedContact::update(const RobotState& state) {
  if (window_.add(state)) {
    if (window_.full()) {
      window_.copyTo(x_.data());
      net_.forward(x_, logit_, work_);
      probability_ = 1 / (1 + std::exp(-double(logit_[0])));
      fired_ = probability_ >= threshold_;
    } else {
      probability_ = 0;
      fired_ = false;
    }
  }
  return fired_;
}

std::string shippedContactModel(const std::string& scenes_dir) { return scenes_dir + "/models/contact.tcn"; }

}  // namespace handover
