#pragma once
// The robot side of a handover, one object for the simulator and a real Panda alike: grasp selection
// (with the reachability model for the -R methods), the contact detector, the task state machine, the
// motion policy of the method (MPC or the reactive baseline) and the obstacle model (the tracked hand as
// a sphere, the camera's line of sight to it, the table). Perception reports hands and grasps with the
// time their images were taken; each robot period the caller reads the robot and calls update(), which
// advances the task and writes the joint command (and gripper actions) through the robot's interfaces.
//
//   frames -> perception --onHand/onGrasps--> HandoverPipeline --write--> RobotHardware, Gripper
//                                                    ^------------read------------'
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/collision/collision_model.h"
#include "controller/motion/motion_policy.h"
#include "controller/mpc/mpc_controller.h"
#include "controller/pipeline/methods.h"
#include "controller/pipeline/motion_stack.h"
#include "controller/pipeline/pipeline_config.h"
#include "controller/robot/gripper.h"
#include "controller/robot/robot_hardware.h"
#include "controller/task/contact_detector.h"
#include "controller/task/grasp_selector.h"
#include "controller/task/reachability.h"
#include "controller/task/task_state_machine.h"

namespace handover {

// What is known of the robot's surroundings before the handover starts (base frame).
struct PipelineScene {
  std::optional<BoxObstacle> table;
  std::optional<Eigen::Vector3d> camera;  // origin of the camera that tracks the hand (the occlusion cost)
};

class HandoverPipeline {
 public:
  // `chain`, `collision`, `robot` and `gripper` must outlive the pipeline. `seed` seeds the MPC's sampling.
  // Throws InputError if the configured place pose cannot be reached.
  HandoverPipeline(const PipelineConfig& config, const Method& method, const KinematicChain& chain,
                   const CollisionModel& collision, RobotHardware& robot, Gripper& gripper, const PipelineScene& scene,
                   std::uint64_t seed, PlannerThreading threading = PlannerThreading::kInline);
  ~HandoverPipeline();
  HandoverPipeline(const HandoverPipeline&) = delete;
  HandoverPipeline& operator=(const HandoverPipeline&) = delete;

  // Body tracking's latest estimate of the hand (time: when its image was taken).
  void onHand(const HandObservation& hand);
  // A grasp generation result for the object in hand, from the image taken at time t.
  void onGrasps(double t, const std::vector<GraspCandidate>& grasps);
  // One robot period from the state just read: the task, then the motion policy; writes the command.
  ReturnType update(const RobotState& state);

  const Method& method() const { return method_; }
  const TaskStateMachine& task() const { return *task_; }
  const MotionRequest& lastRequest() const { return request_; }
  const MotionObstacles& obstacles() const { return obstacles_; }
  // The -R methods' reachability model (selection.reachability); null for the others.
  const ReachabilityModel* reachability() const { return reachability_.get(); }
  // The motion's plans that were late (threaded MPC only): in a row now, and in all.
  int lateStepsInARow() const { return motion_.policy->lateStepsInARow(); }
  int lateSteps() const { return motion_.policy->lateSteps(); }
  // Wall-clock ms of every call, per module: grasp_selection, task, motion_mpc, motion_rmpflow or motion_attractor.
  const std::map<std::string, std::vector<double>>& computeTimes() const { return compute_ms_; }
  // Room for this many calls per module, so that a real robot's 1 kHz loop does not reallocate them.
  void reserveComputeTimes(size_t calls);

 private:
  PipelineConfig config_;
  Method method_;
  RobotHardware& robot_;
  std::unique_ptr<ReachabilityModel> reachability_;  // the -R methods' (selection.reachability)
  GraspSelector selector_;
  std::unique_ptr<ContactDetector> contact_;  // contact.detector's
  std::unique_ptr<TaskStateMachine> task_;
  MotionStack motion_;
  MotionObstacles obstacles_;
  double hand_time_ = -1;
  MotionRequest request_;
  bool started_ = false;
  std::map<std::string, std::vector<double>> compute_ms_;
  std::vector<double>* ms_selection_;
  std::vector<double>* ms_task_;
  std::vector<double>* ms_motion_;
};

}  // namespace handover
