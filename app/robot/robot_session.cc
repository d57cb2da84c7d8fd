#include "app/robot/robot_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace handover {
namespace {

long ticksOf(double seconds, double period) { return std::lround(seconds / period); }
constexpr double kBrakeTau = 0.1;  // s: the controlled stop's velocity decays with this time constant

// rad/s below which the controlled stop may send zero at once: that last step's acceleration and jerk
// stay inside every joint's (possibly speed-scaled) limits, with half of each to spare.
double restVelocity(const JointLimits& l, double dt) {
  double v = 1e9;
  for (int j = 0; j < kDof; ++j) v = std::min({v, 0.5 * l.ddq_max[j] * dt, 0.5 * l.dddq_max[j] * dt * dt});
  return v;
}
constexpr int kLoggedRefusals = 20;

std::string at(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%8.3f ", t);
  return buf;
}

}  // namespace

RobotSession::RobotSession(const EpisodeConfig& config, HandoverPipeline& pipeline, RobotHardware& robot, Gripper& gripper,
                           FrameSource& frames, HandTrackSource& hands, VisionStack& vision, const RobotSessionOptions& options)
    : config_(config), pipeline_(pipeline), robot_(robot), gripper_(gripper), hands_(hands), options_(options),
      worker_(std::make_unique<PerceptionWorker>(frames, vision, options.lockstep)),
      every_segmentation_(std::max(1L, ticksOf(1 / config.segmentation.rate_hz, robot.period()))),
      every_generation_(std::max(1L, ticksOf(1 / config.grasp_generation.rate_hz, robot.period()))),
      latency_segmentation_(ticksOf(config.segmentation.latency_s, robot.period())),
      latency_generation_(ticksOf(config.grasp_generation.latency_s, robot.period())),
      brake_(robot.limits(), robot.period()),
      rest_velocity_(restVelocity(robot.limits(), robot.period())) {
  step_ms_.reserve(static_cast<size_t>(options.time_limit_s / robot.period()) + 5000);  // the stop's periods too
  note("session: " + std::string(options.lockstep ? "lockstep" : "free-running") + " perception and planning, " +
       (options.wall_clock ? "wall clock" : "robot clock") + ", watchdog after " +
       std::to_string(options.watchdog_missed_periods) + " missed periods" + (robot.dryRun() ? ", dry run" : ""));
}

void RobotSession::note(const std::string& line) { log_ += at(state_.time) + line + "\n"; }

void RobotSession::stop(const std::string& outcome, const std::string& reason) {
  if (stopping_) return;
  stopping_ = true;
  stop_outcome_ = outcome;
  stop_reason_ = reason;
  note("stopping (" + outcome + ")" + (reason.empty() ? "" : ": " + reason));
  brake_started_ = false;
}

void RobotSession::finish() { worker_->stop(); }

void RobotSession::fail(const std::string& reason) {
  result_.outcome = "error";
  result_.reason = reason;
  result_.duration_s = state_.time;
  note("error: " + reason);
  ended_ = true;
}

// The controlled stop, one period; true once at rest and finished.
bool RobotSession::brake() {
  JointVelocities cmd;
  if (brake_.dq().cwiseAbs().maxCoeff() < rest_velocity_) {
    cmd.motion_finished = true;  // zero velocity
  } else {
    cmd.dq = brake_.step(-brake_.dq() / kBrakeTau);
  }
  if (robot_.write(cmd) != ReturnType::kOk) {
    fail("the controlled stop was refused: " + robot_.lastError());
    return true;
  }
  return cmd.motion_finished;
}

void RobotSession::measure(long k) {
  if (k == 0) q_start_ = state_.q;
  result_.max_joint_travel_rad = std::max(result_.max_joint_travel_rad, (state_.q - q_start_).cwiseAbs().maxCoeff());
  for (int j = 0; j < kDof; ++j)
    if (options_.full_speed_dq_max[j] > 0)
      result_.peak_joint_speed_fraction = std::max(result_.peak_joint_speed_fraction, std::abs(state_.dq[j]) / options_.full_speed_dq_max[j]);
  const Eigen::Vector3d tcp = state_.O_T_EE.translation();
  if (k > 0) result_.peak_tcp_speed = std::max(result_.peak_tcp_speed, (tcp - tcp_before_).norm() / robot_.period());
  tcp_before_ = tcp;
}

bool RobotSession::step() {
  if (ended_) return false;
  const auto start = std::chrono::steady_clock::now();
  const bool go_on = stepOnce();
  if (step_ms_.size() < step_ms_.capacity())
    step_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return go_on;
}

bool RobotSession::stepOnce() {
  if (robot_.read(state_) != ReturnType::kOk) {
    fail("read: " + robot_.lastError());
    return false;
  }
  const long k = tick_++;
  const double t = state_.time;
  const double dt = robot_.period();
  measure(k);

  if (options_.wall_clock) {
    const auto now = std::chrono::steady_clock::now();
    if (k > 0) {
      const double gap = std::chrono::duration<double>(now - last_wall_).count();
      result_.max_loop_gap_ms = std::max(result_.max_loop_gap_ms, 1000 * gap);
      if (gap > 2 * dt) ++result_.late_loop_periods;
      if (gap > (options_.watchdog_missed_periods + 1) * dt)
        stop("stopped", "watchdog: the loop missed " + std::to_string(static_cast<int>(gap / dt) - 1) + " periods");
    }
    last_wall_ = now;
  }
  if (stopping_) {
    if (!brake_started_) brake_.reset(state_.q_d, state_.dq_d, state_.ddq_d);  // from the last command sent
    brake_started_ = true;
    if (brake()) {
      if (!ended_) {
        result_.outcome = stop_outcome_;
        result_.reason = stop_reason_;
        result_.duration_s = t;
        note("at rest: the motion is finished");
        ended_ = true;
      }
      return false;
    }
    return true;
  }

  if (worker_->failed()) {
    stop("error", "perception stopped on a frame it could not use");
    return true;
  }
  // Perception, in the simulated episode's order: hands, segmentation, grasps (episode_perception.cc).
  // Frames taken up to half a period from now count as now: the clocks' rounding differs.
  HandObservation hand;
  while (hands_.poll(t + dt / 2, hand)) {
    pipeline_.onHand(hand);
    if (hand.time > latest_hand_.time) latest_hand_ = hand;
  }
  if (k % every_segmentation_ == 0)
    worker_->requestSegmentation(t + dt / 2, k + latency_segmentation_, latest_hand_, {state_.q, gripper_.readOnce().width});
  bool segmented = false;
  if (worker_->takeSegmentation(k, segmented) && segmented) ++result_.frames_segmented;
  if (k % every_generation_ == 0) worker_->requestGrasps(k + latency_generation_);
  if (const std::vector<GraspCandidate>* grasps = worker_->takeGrasps(k)) {
    pipeline_.onGrasps(t, *grasps);
    ++result_.grasp_results;
  }

  if (pipeline_.update(state_) != ReturnType::kOk) {
    if (result_.rejected_commands < kLoggedRefusals) note("refused: " + robot_.lastError());
    ++result_.rejected_commands;
    if (options_.stop_on_refusal) stop("stopped", "a command was refused: " + robot_.lastError());
  }
  result_.late_plan_steps = pipeline_.lateSteps();
  if (stopping_) return true;
  if (pipeline_.lateStepsInARow() >= options_.watchdog_missed_periods)
    stop("stopped", "watchdog: the MPC's plan was late for " + std::to_string(pipeline_.lateStepsInARow()) +
                        " control steps in a row");
  else if (pipeline_.task().times().done >= 0)
    stop("done", "");
  else if (t >= options_.time_limit_s)
    stop("time_limit", "no handover done within " + std::to_string(options_.time_limit_s) + " s");
  return true;
}

}  // namespace handover
