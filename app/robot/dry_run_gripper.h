#pragma once
// A dry run's gripper: actions are checked as the real one checks them, but nothing moves;
// it reports the real gripper's state.
#include "controller/robot/gripper.h"

namespace handover {

class DryRunGripper final : public Gripper {
 public:
  explicit DryRunGripper(Gripper& real, const GripperLimits& limits = {}) : real_(real), limits_(limits) {}
  bool move(double width, double speed) override {
    return validMove(limits_, width, speed);
  }
  bool grasp(double width, double speed, double force, double eps_inner, double eps_outer) override {
    return validGrasp(limits_, width, speed, force, eps_inner, eps_outer);
  }
  void stop() override {}
  GripperState readOnce() const override { return real_.readOnce(); }

 private:
  Gripper& real_;
  GripperLimits limits_;
};

}  // namespace handover
