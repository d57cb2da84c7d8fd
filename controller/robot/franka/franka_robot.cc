#include "controller/robot/franka/franka_robot.h"

#include <chrono>

#include <franka/exception.h>

#include "controller/common/input_error.h"

namespace handover {
namespace {

template <size_t N>
Eigen::Matrix<double, N, 1> vec(const std::array<double, N>& a) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(a.data());
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

RobotState fromFranka(const franka::RobotState& s, const KinematicChain& chain, double t0) {
  RobotState r;
  r.q = vec(s.q);
  r.dq = vec(s.dq);
  r.tau_J = vec(s.tau_J);
  r.O_T_EE = chain.tipPose(r.q);
  r.O_F_ext_hat_K = vec(s.O_F_ext_hat_K);
  r.F_ft_sensor.setZero();  // a Panda has no wrist force/torque sensor
  r.time = s.time.toSec() - t0;
  return r;
}

FrankaRobot::FrankaRobot(const std::string& ip, const KinematicChain& chain, franka::RealtimeConfig realtime)
    : RobotHardware(chain.limits(), 0.001), chain_(chain) {
  try {
    robot_ = std::make_unique<franka::Robot>(ip, realtime);
  } catch (const franka::Exception& e) {
    throw InputError("--robot-ip", ip, std::string("libfranka cannot connect: ") + e.what());
  }
}

ReturnType FrankaRobot::onConfigure() {
  try {
    state_ = robot_->readOnce();
  } catch (const franka::Exception& e) {
    return backendError(std::string("configure: libfranka: ") + e.what());
  }
  t0_ = state_.time.toSec();
  return ReturnType::kOk;
}

void FrankaRobot::measure(RobotState& state) {
  const RobotState s = fromFranka(state_, chain_, t0_);
  state.q = s.q;
  state.dq = s.dq;
  state.tau_J = s.tau_J;
  state.O_T_EE = s.O_T_EE;
  state.O_F_ext_hat_K = s.O_F_ext_hat_K;
  state.F_ft_sensor = s.F_ft_sensor;
  state.time = s.time;
}

void FrankaRobot::applySetpoint(const Vec7&, const Vec7& dq_d) {
  if (dryRun()) return;
  for (int j = 0; j < kDof; ++j) dq_command_[j] = dq_d[j];
}

ReturnType FrankaRobot::run(const std::function<bool()>& step) {
  bool first = true;
  auto take = [&](const franka::RobotState& s) {
    state_ = s;
    if (first) t0_ = s.time.toSec();  // the program's clock starts with its first period
    first = false;
  };
  try {
    if (dryRun()) {
      robot_->read([&](const franka::RobotState& s) {
        take(s);
        return step();
      });
      return ReturnType::kOk;
    }
    dq_command_.fill(0.0);
    robot_->control(
        [&](const franka::RobotState& s, franka::Duration) -> franka::JointVelocities {
          take(s);
          const bool go_on = step();
          const franka::JointVelocities command(dq_command_);
          return go_on ? command : franka::MotionFinished(command);
        },
        franka::ControllerMode::kJointImpedance, /*limit_rate=*/false, franka::kMaxCutoffFrequency);
  } catch (const franka::ControlException& e) {
    // The state libfranka received last is in its log: the one that made it throw (a reflex's).
    if (!e.log.empty()) state_ = e.log.back().state;
    return backendError(e.what());  // libfranka's messages start with "libfranka: "
  } catch (const franka::Exception& e) {
    return backendError(e.what());
  } catch (const std::exception& e) {
    return backendError(std::string("in the control loop: ") + e.what());
  }
  return ReturnType::kOk;
}

FrankaGripper::FrankaGripper(const std::string& ip) {
  try {
    gripper_ = std::make_unique<franka::Gripper>(ip);
    const franka::GripperState s = gripper_->readOnce();
    state_width_ = s.width;
    state_max_width_ = s.max_width;
    limits_.max_width = s.max_width;
  } catch (const franka::Exception& e) {
    throw InputError("--robot-ip", ip, std::string("libfranka cannot connect to the gripper: ") + e.what());
  }
  thread_ = std::thread([this] { run(); });
}

FrankaGripper::~FrankaGripper() {
  stop_ = true;
  thread_.join();
}

void FrankaGripper::submit(const Command& command) {
  {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    pending_ = command;
  }
  has_pending_.store(true, std::memory_order_release);
}

bool FrankaGripper::move(double width, double speed) {
  if (!validMove(limits_, width, speed)) return false;
  submit({kMove, width, speed, 0, 0, 0});
  return true;
}

bool FrankaGripper::grasp(double width, double speed, double force, double eps_inner, double eps_outer) {
  if (!validGrasp(limits_, width, speed, force, eps_inner, eps_outer)) return false;
  submit({kGrasp, width, speed, force, eps_inner, eps_outer});
  return true;
}

void FrankaGripper::stop() { submit({kStop}); }

GripperState FrankaGripper::readOnce() const {
  GripperState s;
  s.width = state_width_;
  s.max_width = state_max_width_;
  s.is_grasped = state_grasped_;
  s.busy = running_.load() || has_pending_.load();
  s.last_action_succeeded = state_succeeded_;
  s.time = state_time_;
  return s;
}

void FrankaGripper::run() {
  const double t0 = now();
  while (!stop_) {
    if (!has_pending_.load(std::memory_order_acquire)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    running_ = true;  // before the slot empties: busy never reads false in between
    Command c;
    {
      std::lock_guard<std::mutex> lock(pending_mutex_);
      c = pending_;
      has_pending_.store(false, std::memory_order_release);
    }
    try {
      if (c.action == kMove) state_succeeded_ = gripper_->move(c.width, c.speed);
      else if (c.action == kGrasp) state_succeeded_ = gripper_->grasp(c.width, c.speed, c.force, c.eps_inner, c.eps_outer);
      else if (c.action == kStop) gripper_->stop();
      // The width after the action (readOnce waits for the gripper's next state; not polled while idle,
      // so that shutting down never waits on a gripper that went quiet).
      const franka::GripperState s = gripper_->readOnce();
      state_width_ = s.width;
      state_grasped_ = s.is_grasped;
      state_time_ = now() - t0;
    } catch (const franka::Exception&) {
      if (c.action == kMove || c.action == kGrasp) state_succeeded_ = false;
    }
    running_ = false;
  }
}

}  // namespace handover
