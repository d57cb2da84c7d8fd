#pragma once
// The Panda through libfranka (the FCI): FrankaRobot is its RobotHardware, FrankaGripper its Gripper, and
// FrankaControlLoop runs the real-robot program's 1 kHz step inside libfranka's joint-velocity control
// callback. Compiled only where libfranka is installed (find_package(Franka)).
//
// The callback copies the robot state (fixed-size arrays), runs the step (which reads and writes through
// RobotHardware, so every command passes the refusal checks) and returns the accepted velocity; libfranka's
// own rate limiter is off (our validator enforces the limits, scaled by --speed-scale if asked). A dry run
// streams the states with franka::Robot::read and commands nothing. A libfranka exception ends the loop
// as kError with its message; the last state it delivered is kept.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <franka/gripper.h>
#include <franka/robot.h>

#include "controller/robot/control_loop.h"
#include "controller/kinematics/kinematic_chain.h"
#include "controller/robot/gripper.h"
#include "controller/robot/robot_hardware.h"

namespace handover {

// franka::RobotState to ours: joints and torques as measured, the TCP from our chain's forward
// kinematics of q (the same TCP as the simulator's), the estimated external wrench, time from `t0`.
RobotState fromFranka(const franka::RobotState& s, const KinematicChain& chain, double t0);

class FrankaRobot final : public RobotHardware {
 public:
  // Connects to the robot at `ip`; throws InputError naming --robot-ip if libfranka cannot. libfranka
  // refuses to control without realtime scheduling (a PREEMPT_RT kernel) unless told to ignore it.
  FrankaRobot(const std::string& ip, const KinematicChain& chain,
              franka::RealtimeConfig realtime = franka::RealtimeConfig::kEnforce);
  // Runs step() once per period inside libfranka's control loop until it returns false (then the last
  // command, which must be at rest, is sent as MotionFinished). kError if libfranka threw.
  ReturnType run(const std::function<bool()>& step);
  const franka::RobotState& lastFrankaState() const { return state_; }

 protected:
  void measure(RobotState& state) override;
  void applySetpoint(const Vec7& q_d, const Vec7& dq_d) override;
  ReturnType onConfigure() override;

 private:
  const KinematicChain& chain_;
  std::unique_ptr<franka::Robot> robot_;
  franka::RobotState state_{};
  double t0_ = -1;
  std::array<double, 7> dq_command_{};
};

class FrankaControlLoop final : public ControlLoop {
 public:
  explicit FrankaControlLoop(FrankaRobot& robot) : robot_(robot) {}
  void run(const std::function<bool()>& step) override { robot_.run(step); }

 private:
  FrankaRobot& robot_;
};

// franka::Gripper's calls block for the whole motion: they run in the gripper's own thread, as the
// Gripper interface asks (move/grasp return at once, readOnce reports busy and the outcome). A command
// given while another runs waits in one pending slot (the latest wins) and starts when it ends; stop()
// too (libfranka's connection is not shared between threads). The slot's mutex is held only to copy a
// command's five numbers, never during a libfranka call. The width and is_grasped are read after each
// action.
class FrankaGripper final : public Gripper {
 public:
  explicit FrankaGripper(const std::string& ip);
  ~FrankaGripper() override;
  bool move(double width, double speed) override;
  bool grasp(double width, double speed, double force, double epsilon_inner = 0.005, double epsilon_outer = 0.005) override;
  void stop() override;
  GripperState readOnce() const override;

 private:
  enum Action : int { kNone, kMove, kGrasp, kStop };
  struct Command {
    Action action = kNone;
    double width = 0, speed = 0, force = 0, eps_inner = 0, eps_outer = 0;
  };
  void submit(const Command& command);
  void run();

  std::unique_ptr<franka::Gripper> gripper_;
  GripperLimits limits_;
  std::mutex pending_mutex_;
  Command pending_;                    // under pending_mutex_
  std::atomic<bool> has_pending_{false}, running_{false}, stop_{false};
  std::atomic<double> state_width_{0}, state_max_width_{0.08}, state_time_{0};
  std::atomic<bool> state_grasped_{false}, state_succeeded_{false};
  std::thread thread_;
};

}  // namespace handover
