#pragma once
// The real-robot program's loop: frames -> the vision stack (its own thread) -> HandoverPipeline (the
// MPC in its own thread) -> the robot's interfaces. step() is the pipeline's 1 kHz part, called by the
// backend's control loop (libfranka's control callback, or the mock's timed loop); it takes the
// perception results and the MPC's plan without locks and writes one command through the refusal checks.
//
// Safety: a watchdog stops the robot (a controlled stop: the commanded velocity brought to rest within
// the limits, then motion_finished) when the MPC's plan is late for `watchdog_missed_periods` control
// steps in a row, or, on the wall clock, when the loop itself misses that many periods. A refused
// command is counted and logged; the robot holds, and the pipeline replans from where it holds.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "app/robot/perception_worker.h"
#include "benchmarks/harness/episode_config.h"
#include "controller/pipeline/handover_pipeline.h"
#include "controller/robot/acceleration_integrator.h"

namespace handover {

struct RobotSessionOptions {
  bool lockstep = true;   // results taken at their configured latencies (a mock robot on a recording)
  bool wall_clock = false;  // the loop runs in real time: the watchdog watches its periods too
  int watchdog_missed_periods = 2;
  bool stop_on_refusal = false;  // a real robot: a refused command starts the controlled stop
  double time_limit_s = 25;
  Vec7 full_speed_dq_max = Vec7::Zero();  // the robot's own velocity limits (before any speed scale)
};

struct RobotSessionResult {
  std::string outcome = "running";  // done | time_limit | stopped (watchdog) | error
  std::string reason;
  double duration_s = 0;
  int rejected_commands = 0, late_plan_steps = 0, frames_segmented = 0, grasp_results = 0;
  int late_loop_periods = 0;  // wall clock: periods the loop started more than one period late
  double max_loop_gap_ms = 0;
  // Measured: the farthest any joint got from where it started (a dry run: 0), the fastest joint as a
  // fraction of its full-speed limit, the TCP's peak speed.
  double max_joint_travel_rad = 0, peak_joint_speed_fraction = 0, peak_tcp_speed = 0;
};

class RobotSession {
 public:
  // Everything passed by reference must outlive the session.
  RobotSession(const EpisodeConfig& config, HandoverPipeline& pipeline, RobotHardware& robot, Gripper& gripper,
               FrameSource& frames, HandTrackSource& hands, VisionStack& vision, const RobotSessionOptions& options);

  // One robot period; false once the session has ended (the robot then at rest with motion_finished).
  bool step();
  // The loop's driver reports an exception it caught (libfranka's): the session ends with an error.
  void fail(const std::string& reason);
  // After the loop: stops the perception thread, so that its timings and errors may be read.
  void finish();

  const RobotSessionResult& result() const { return result_; }
  const RobotState& lastState() const { return state_; }
  // The session's own log: start, refusals, the watchdog, the end, with robot times.
  const std::string& log() const { return log_; }
  const PerceptionWorker& perception() const { return *worker_; }  // after finish()
  // Wall-clock ms of every step (the 1 kHz part: perception results, task, motion, the command).
  const std::vector<double>& stepMs() const { return step_ms_; }

 private:
  bool stepOnce();
  void note(const std::string& line);
  void measure(long k);
  void stop(const std::string& outcome, const std::string& reason);
  bool brake();

  const EpisodeConfig& config_;
  HandoverPipeline& pipeline_;
  RobotHardware& robot_;
  Gripper& gripper_;
  HandTrackSource& hands_;
  RobotSessionOptions options_;
  std::unique_ptr<PerceptionWorker> worker_;
  long every_segmentation_, every_generation_, latency_segmentation_, latency_generation_;
  RobotState state_;
  HandObservation latest_hand_;
  Vec7 q_start_ = Vec7::Zero();
  Eigen::Vector3d tcp_before_ = Eigen::Vector3d::Zero();
  long tick_ = 0;
  bool stopping_ = false, ended_ = false, brake_started_ = false;
  std::string stop_outcome_, stop_reason_;
  AccelerationIntegrator brake_;
  double rest_velocity_;
  std::chrono::steady_clock::time_point last_wall_;
  RobotSessionResult result_;
  std::vector<double> step_ms_;  // reserved for the time limit: no reallocation in the loop
  std::string log_;
};

}  // namespace handover
