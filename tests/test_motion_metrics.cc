// MotionMetrics: TCP speed, acceleration and jerk by central differences of 10 ms-spaced samples of the
// 1 kHz trajectory, checked on motions whose derivatives are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "benchmarks/harness/motion_metrics.h"

namespace handover {
namespace {

MotionMetrics sampled(double seconds, const std::function<Eigen::Vector3d(double)>& p) {
  MotionMetrics m;  // 1 kHz samples, every 10th used
  for (int k = 0; k <= static_cast<int>(std::lround(seconds * 1000)); ++k) m.add(p(k * 0.001));
  return m;
}

TEST(MotionMetrics, ConstantVelocityHasThatSpeedAndNoAccelerationOrJerk) {
  const Eigen::Vector3d v(0.3, -0.4, 0.0);  // 0.5 m/s
  const MotionMetrics m = sampled(2.0, [&](double t) { return Eigen::Vector3d(v * t); });
  EXPECT_NEAR(m.speed().median, 0.5, 1e-9);
  EXPECT_NEAR(m.speed().max, 0.5, 1e-9);
  EXPECT_LT(m.acceleration().max, 1e-6);
  EXPECT_LT(m.jerk().max, 1e-3);
  EXPECT_EQ(m.speed().count, 199);  // 201 samples at 10 ms, central differences drop the ends
  EXPECT_EQ(m.jerk().count, 197);
}

TEST(MotionMetrics, CubicHasTheExactJerkAndAccelerationOfItsDerivatives) {
  // p = t^3 (m) along x: v = 3 t^2, a = 6 t, j = 6, all exact for central differences of a cubic
  // except the speed's h^2 term (v + h^2).
  const MotionMetrics m = sampled(1.0, [](double t) { return Eigen::Vector3d(t * t * t, 0, 0); });
  EXPECT_NEAR(m.jerk().median, 6.0, 1e-6);
  EXPECT_NEAR(m.jerk().max, 6.0, 1e-6);
  EXPECT_NEAR(m.acceleration().max, 6.0 * 0.99, 1e-6);  // the last interior sample, t = 0.99 s
  EXPECT_NEAR(m.speed().max, 3 * 0.99 * 0.99 + 0.01 * 0.01, 1e-9);
}

TEST(MotionMetrics, MillisecondRippleDoesNotReachTheJerk) {
  // A 500 Hz ripple of 0.1 mm on top of rest: the 10 ms sampling sees it at the same phase every time.
  const MotionMetrics m = sampled(1.0, [](double t) { return Eigen::Vector3d(1e-4 * std::sin(2 * M_PI * 500 * t), 0, 0); });
  EXPECT_LT(m.jerk().max, 1e-3);
  EXPECT_LT(m.speed().max, 1e-6);
}

TEST(MotionMetrics, JerkByPhaseCountsOnlyThatPhasesSamples) {
  // A cubic (jerk 6) for the first second in the approach, then a constant speed (jerk 0) in the grasp
  // phase; nothing in the drop phase. The stencil reaches 20 ms across the switch at 1 s.
  MotionMetrics m;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * 0.001;
    const bool cubic = t <= 1.0;
    m.add(Eigen::Vector3d(cubic ? t * t * t : 1 + 3 * (t - 1), 0, 0), cubic ? MotionPhase::kApproach : MotionPhase::kGrasp);
  }
  const Stats approach = m.jerk(MotionPhase::kApproach), grasp = m.jerk(MotionPhase::kGrasp);
  EXPECT_EQ(approach.count, 99);  // samples 2..100 of 201
  EXPECT_EQ(grasp.count, 98);     // 101..198
  EXPECT_NEAR(approach.median, 6.0, 1e-6);
  EXPECT_LT(grasp.median, 1e-6);
  EXPECT_GT(grasp.max, 1.0);  // the samples whose stencil reaches back over the switch
  EXPECT_EQ(m.jerk(MotionPhase::kDrop).count, 0);
  EXPECT_EQ(m.jerk().count, approach.count + grasp.count);
}

TEST(MotionMetrics, TooFewSamplesGiveEmptyStatistics) {
  const MotionMetrics m = sampled(0.02, [](double t) { return Eigen::Vector3d(t, 0, 0); });  // 3 samples used
  EXPECT_EQ(m.speed().count, 1);
  EXPECT_EQ(m.jerk().count, 0);
  EXPECT_EQ(m.jerk().max, 0.0);
}

}  // namespace
}  // namespace handover
