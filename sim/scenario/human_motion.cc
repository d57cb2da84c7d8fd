#include "sim/scenario/human_motion.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace handover {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Hand tremor while holding still: slow postural sway plus physiological tremor (8-12 Hz), as a
// fixed mix of sines with seeded phases. Weights sum to one, so each axis stays within the amplitude.
constexpr std::array<double, 4> kTremorHz{0.31, 0.83, 1.7, 9.0};
constexpr std::array<double, 4> kTremorWeight{0.45, 0.3, 0.15, 0.1};
constexpr double kClearFraction = 0.3;  // of a retreat spent backing off the object
// Of the rest of it: pulling back toward the body takes the first 60%, the sideways move the last 60%.
constexpr double kPullFraction = 0.6, kSideStart = 0.4;

}  // namespace

double minimumJerk(double tau) {
  const double s = std::clamp(tau, 0.0, 1.0);
  return s * s * s * (10 + s * (-15 + 6 * s));
}

HumanMotion::HumanMotion(const Scenario& scenario) : s_(scenario) {
  const Pose T_palm_object = s_.holdingWay().T_object_palm().inverse();
  p_palm_object_ = T_palm_object.translation();
  axis_world_ = (s_.R_world_palm * T_palm_object.linear()).col(2);
  // The human faces the robot across the table: the body is along the horizontal from the robot's base
  // (the world origin) to the shoulder.
  toward_body_ = Eigen::Vector3d(s_.body.shoulder.x(), s_.body.shoulder.y(), 0);
  toward_body_ = toward_body_.norm() > 1e-9 ? toward_body_.normalized() : Eigen::Vector3d::UnitX();
  back_off_ = -s_.R_world_palm.col(2) * s_.retreat_clearance_m;  // a scripted withdrawal's
  std::mt19937_64 rng(s_.seed);
  std::uniform_real_distribution<double> phase(0, 2 * kPi);
  for (auto& p : tremor_phase_) p = {phase(rng), phase(rng), phase(rng)};
}

void HumanMotion::startRotation(double t) {
  if (rotation_start_ < 0 && s_.rotate_deg != 0) rotation_start_ = t;
}

void HumanMotion::startPush(double t, const Eigen::Vector3d& direction_world) {
  if (push_start_ >= 0 || s_.push_distance_m <= 0 || direction_world.norm() < 1e-9) return;
  push_start_ = t;
  push_direction_ = direction_world.normalized();
}

void HumanMotion::startRetreat(double t, const Eigen::Vector3d& away_from_robot) {
  if (retreat_start_ >= 0) return;
  retreat_start_ = t + s_.retreat_delay_s;
  if (s_.withdraw_at_s && t >= *s_.withdraw_at_s) return;  // already leaving on the withdrawal's path
  Eigen::Vector3d aside(away_from_robot.x(), away_from_robot.y(), 0);
  aside = aside.norm() > 1e-9 ? aside.normalized() : Eigen::Vector3d::Zero();
  back_off_ = -s_.R_world_palm.col(2) * s_.retreat_clearance_m + aside * s_.retreat_aside_m;
}

Pose HumanMotion::T_world_palm(double t) const {
  const double approach = s_.approach_duration_s > 0 ? minimumJerk((t - s_.approach_start_s) / s_.approach_duration_s)
                                                     : (t >= s_.approach_start_s ? 1.0 : 0.0);
  // Withdrawal (scripted) and retreat (after letting go) both return the hand to rest; the earlier wins.
  // The hand first backs off the object along its palm normal and aside from the gripper (the first 30%
  // of the time), then pulls back toward the body before it moves sideways to rest: leaving sideways at
  // once, its fingers would sweep through the gripper that now holds the object, or through the arm that
  // reached for it.
  auto linear = [&](double start, double duration) { return start < 0 ? 0.0 : std::clamp((t - start) / duration, 0.0, 1.0); };
  double back = linear(retreat_start_, s_.retreat_duration_s);
  if (s_.withdraw_at_s) back = std::max(back, linear(*s_.withdraw_at_s, s_.withdraw_duration_s));
  const double clear = minimumJerk(back / kClearFraction), leave = (back - kClearFraction) / (1 - kClearFraction);
  const double pull = minimumJerk(leave / kPullFraction), side = minimumJerk((leave - kSideStart) / (1 - kSideStart));

  const Eigen::Vector3d out = s_.hand_position - s_.rest_position;
  const Eigen::Vector3d toward_body = toward_body_ * toward_body_.dot(out);
  Eigen::Vector3d p = s_.rest_position + toward_body * (approach * (1 - pull)) + (out - toward_body) * (approach * (1 - side));
  p += back_off_ * (clear * (1 - side));
  p += push_direction_ * (s_.push_distance_m * progress(t, push_start_, s_.push_duration_s) * (1 - side));
  const double held_out = approach * (1 - pull);
  for (size_t k = 0; k < kTremorHz.size(); ++k)
    for (int a = 0; a < 3; ++a)
      p[a] += held_out * s_.tremor_m * kTremorWeight[k] * std::sin(2 * kPi * kTremorHz[k] * t + tremor_phase_[k][a]);

  Pose T = Pose::Identity();
  T.linear() = s_.R_world_palm;
  T.translation() = p;
  const double angle = s_.rotate_deg * kPi / 180 * progress(t, rotation_start_, s_.rotate_duration_s);
  if (angle != 0) {
    // Turn the hand about the object's standing axis through the object's origin, as a wrist turn would.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis_world_).toRotationMatrix();
    const Eigen::Vector3d c = T * p_palm_object_;
    T.linear() = R * T.linear();
    T.translation() = c + R * (p - c);
  }
  return T;
}

}  // namespace handover
