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

}  // namespace

double minimumJerk(double tau) {
  const double s = std::clamp(tau, 0.0, 1.0);
  return s * s * s * (10 + s * (-15 + 6 * s));
}

HumanMotion::HumanMotion(const Scenario& scenario) : s_(scenario) {
  const Pose T_palm_object = s_.holdingWay().T_object_palm().inverse();
  p_palm_object_ = T_palm_object.translation();
  axis_world_ = (s_.R_world_palm * T_palm_object.linear()).col(2);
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

void HumanMotion::startRetreat(double t) {
  if (retreat_start_ < 0) retreat_start_ = t + s_.retreat_delay_s;
}

Pose HumanMotion::T_world_palm(double t) const {
  const double approach = s_.approach_duration_s > 0 ? minimumJerk((t - s_.approach_start_s) / s_.approach_duration_s)
                                                     : (t >= s_.approach_start_s ? 1.0 : 0.0);
  // Withdrawal (scripted) and retreat (after letting go) both return the hand to rest; the earlier wins.
  // The hand first backs off the object along its palm normal (the first 30% of the time), then goes to
  // rest: leaving sideways, its fingers would sweep through the gripper that now holds the object.
  auto linear = [&](double start, double duration) { return start < 0 ? 0.0 : std::clamp((t - start) / duration, 0.0, 1.0); };
  double back = linear(retreat_start_, s_.retreat_duration_s);
  if (s_.withdraw_at_s) back = std::max(back, linear(*s_.withdraw_at_s, s_.withdraw_duration_s));
  const double clear = minimumJerk(back / kClearFraction), away = minimumJerk((back - kClearFraction) / (1 - kClearFraction));
  const double out = approach * (1 - away);

  Eigen::Vector3d p = s_.rest_position + (s_.hand_position - s_.rest_position) * out;
  p -= s_.R_world_palm.col(2) * (s_.retreat_clearance_m * clear * (1 - away));
  p += push_direction_ * (s_.push_distance_m * progress(t, push_start_, s_.push_duration_s) * (1 - away));
  for (size_t k = 0; k < kTremorHz.size(); ++k)
    for (int a = 0; a < 3; ++a)
      p[a] += out * s_.tremor_m * kTremorWeight[k] * std::sin(2 * kPi * kTremorHz[k] * t + tremor_phase_[k][a]);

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
