// CommandValidator: the next setpoint implied by a command is checked against position, velocity,
// acceleration and jerk limits, one period apart; a refused command leaves the setpoint as it was.
#include <gtest/gtest.h>

#include <limits>

#include "controller/robot/command_validator.h"

namespace handover {
namespace {

constexpr double kDt = 0.001;

// Round numbers instead of the Panda's, so each case's arithmetic is plain.
JointLimits limits() {
  JointLimits L;
  L.q_min = Vec7::Constant(-1);
  L.q_max = Vec7::Constant(1);
  L.dq_max = Vec7::Constant(2);
  L.ddq_max = Vec7::Constant(10);
  L.dddq_max = Vec7::Constant(5000);
  L.tau_max = Vec7::Constant(10);
  return L;
}

Vec7 unit(int joint, double value) {
  Vec7 v = Vec7::Zero();
  v[joint] = value;
  return v;
}

TEST(CommandValidator, AnAcceptedVelocityBecomesTheSetpointOnePeriodOn) {
  CommandValidator v(limits(), kDt);
  v.reset(Vec7::Zero(), Vec7::Zero());
  std::string why;
  const Vec7 dq = unit(2, 0.004);  // from rest: acceleration 4, jerk 4000, inside
  ASSERT_TRUE(v.acceptVelocity(dq, why)) << why;
  EXPECT_EQ(v.dq_d(), dq);
  EXPECT_NEAR(v.q_d()[2], 0.004 * kDt, 1e-15);
  EXPECT_NEAR(v.ddq_d()[2], 4.0, 1e-9);
}

TEST(CommandValidator, EachLimitIsRefusedWithItsJointAndTheSetpointKept) {
  struct Case {
    Vec7 q0, dq0, command;
    const char* says;
  };
  // Started moving at 1.9 rad/s, the velocity case stays inside acceleration and jerk.
  const Case cases[] = {
      {Vec7::Zero(), Vec7::Zero(), unit(1, 0.0051), "joint 2 jerk"},                // 5100 rad/s^3
      {Vec7::Zero(), unit(0, 1.9), unit(0, 1.9) + unit(0, 0.0101), "joint 1 acceleration"},  // 10.1 rad/s^2, jerk from 0 ...
      {Vec7::Zero(), unit(4, 1.999), unit(4, 2.001), "joint 5 velocity"},
      {unit(6, 0.9999), unit(6, 0.2), unit(6, 0.2), "joint 7 position"},              // 0.9999 + 0.0002 > 1
  };
  for (const Case& c : cases) {
    CommandValidator v(limits(), kDt);
    v.reset(c.q0, c.dq0);
    std::string why;
    EXPECT_FALSE(v.acceptVelocity(c.command, why)) << c.says;
    EXPECT_NE(why.find(c.says), std::string::npos) << why;
    EXPECT_EQ(v.q_d(), c.q0);
    EXPECT_EQ(v.dq_d(), c.dq0);
  }
}

TEST(CommandValidator, AccelerationIsCheckedBeforeJerkCanHideIt) {
  // Acceleration ramped up at the jerk limit passes 10 rad/s^2 after 2 ms: refused there, by name.
  CommandValidator v(limits(), kDt);
  v.reset(Vec7::Zero(), Vec7::Zero());
  std::string why;
  double dq = 0, ddq = 0;
  int accepted = 0;
  for (int k = 0; k < 10; ++k) {
    ddq += 0.999 * 5000 * kDt;
    dq += ddq * kDt;
    if (!v.acceptVelocity(unit(3, dq), why)) break;
    ++accepted;
  }
  EXPECT_EQ(accepted, 2);
  EXPECT_NE(why.find("joint 4 acceleration"), std::string::npos) << why;
}

TEST(CommandValidator, ACommandExactlyAtALimitIsNotRefusedForRounding) {
  // At the speed limit, position commands one period apart imply (q1 - q0) / dt, which rounds to a hair
  // above 2 rad/s for many q0: still accepted.
  int refused = 0;
  for (int i = 0; i < 100; ++i) {
    const double q0 = -0.9 + 0.017 * i;
    CommandValidator v(limits(), kDt);
    v.reset(unit(0, q0), unit(0, 2.0));
    std::string why;
    refused += !v.acceptPosition(unit(0, q0 + 2.0 * kDt), why);
  }
  EXPECT_EQ(refused, 0);
}

TEST(CommandValidator, PositionCommandsImplyTheirVelocity) {
  CommandValidator v(limits(), kDt);
  v.reset(Vec7::Zero(), Vec7::Zero());
  std::string why;
  ASSERT_TRUE(v.acceptPosition(unit(5, 0.004 * kDt), why)) << why;  // velocity 0.004 rad/s
  EXPECT_NEAR(v.dq_d()[5], 0.004, 1e-12);
  EXPECT_FALSE(v.acceptPosition(unit(5, 0.1), why));  // 100 rad/s in one period
  EXPECT_NE(why.find("joint 6"), std::string::npos) << why;
}

TEST(CommandValidator, NonFiniteCommandsAreRefused) {
  CommandValidator v(limits(), kDt);
  v.reset(Vec7::Zero(), Vec7::Zero());
  std::string why;
  EXPECT_FALSE(v.acceptVelocity(unit(0, std::numeric_limits<double>::quiet_NaN()), why));
  EXPECT_NE(why.find("non-finite joint velocity"), std::string::npos) << why;
  EXPECT_FALSE(v.acceptPosition(unit(0, std::numeric_limits<double>::infinity()), why));
  EXPECT_NE(why.find("non-finite joint position"), std::string::npos) << why;
  EXPECT_EQ(v.q_d(), Vec7::Zero());
  EXPECT_THROW(CommandValidator(limits(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace handover
