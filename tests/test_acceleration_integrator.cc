// The acceleration integrator: its commands stay inside the jerk and acceleration limits, also when it
// takes over mid-motion from another controller (the MPC handing over to the straight line in).
#include <gtest/gtest.h>

#include "controller/robot/acceleration_integrator.h"

namespace handover {
namespace {

JointLimits limits() {
  JointLimits L;
  L.q_min = Vec7::Constant(-3);
  L.q_max = Vec7::Constant(3);
  L.dq_max = Vec7::Constant(2);
  L.ddq_max = Vec7::Constant(15);
  L.dddq_max = Vec7::Constant(7500);
  return L;
}

TEST(AccelerationIntegrator, TakingOverMidMotionKeepsTheJerkInsideTheLimit) {
  const JointLimits L = limits();
  const double dt = 0.001;
  AccelerationIntegrator first(L, dt), second(L, dt);
  first.reset(Vec7::Zero(), Vec7::Zero());
  for (int k = 0; k < 100; ++k) first.step(Vec7::Constant(-12));  // braking hard when the other takes over
  ASSERT_LT(first.ddq()[0], -10);
  second.reset(first.q(), first.dq(), first.ddq());
  const Vec7 before = first.ddq();
  second.step(Vec7::Constant(12));  // the new controller wants the opposite at once
  const double jerk = ((second.ddq() - before) / dt).cwiseAbs().maxCoeff();
  EXPECT_LE(jerk, 0.9 * L.dddq_max[0] + 1e-6);
  // Started from rest instead, the same step would be a jump of 10+ rad/s^2 in one millisecond.
  AccelerationIntegrator from_rest(L, dt);
  from_rest.reset(first.q(), first.dq());
  from_rest.step(Vec7::Constant(12));
  EXPECT_GT(((from_rest.ddq() - before) / dt).cwiseAbs().maxCoeff(), L.dddq_max[0]);
}

}  // namespace
}  // namespace handover
