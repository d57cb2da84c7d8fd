#include "controller/pipeline/handover_pipeline.h"

#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/common/scoped_timer.h"
#include "controller/kinematics/inverse_kinematics.h"
#include "controller/learned/learned_contact.h"
#include "controller/learned/learned_reachability.h"
#include "controller/robot/panda_constants.h"
#include "controller/task/ik_reachability.h"

namespace handover {
namespace {

Pose placePose(const Eigen::Vector3d& p) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // pointing down
  T.translation() = p;
  return T;
}

// The -R methods' model; none for the others.
std::unique_ptr<ReachabilityModel> makeReachability(const GraspSelectionConfig& c, const Method& method, const KinematicChain& chain) {
  if (!method.reachability) return nullptr;
  if (c.reachability == "learned")
    return std::make_unique<LearnedReachability>(LearnedReachability::load(shippedReachabilityModel(scenesDir())));
  return std::make_unique<IkReachability>(chain, defaultIkSeeds());
}

std::unique_ptr<ContactDetector> makeContactDetector(const ContactConfig& c) {
  if (c.detector == "learned")
    return std::make_unique<LearnedContact>(LearnedContact::loadNet(shippedContactModel(scenesDir())), c.probability,
                                            c.learned_consecutive, c.learned_blank_s);
  return std::make_unique<ForceThresholdContact>(c.threshold);
}

}  // namespace

HandoverPipeline::HandoverPipeline(const PipelineConfig& config, const Method& method, const KinematicChain& chain,
                                   const CollisionModel& collision, RobotHardware& robot, Gripper& gripper,
                                   const PipelineScene& scene, std::uint64_t seed, PlannerThreading threading)
    : config_(config),
      method_(method),
      robot_(robot),
      reachability_(makeReachability(config.selection, method, chain)),
      selector_(config.selection, reachability_.get(), chain.tipPose(pandaHome())),
      contact_(makeContactDetector(config.contact)) {
  const Vec7 q_home = pandaHome();
  const IkResult place = solveIk(chain, placePose(config.task.place_position), q_home);
  if (!place.converged) throw InputError("task", "place_position", "not reachable with the TCP pointing down");
  TaskConfig task_config = config.task;
  task_config.goal_set = method.goal_set;
  task_ = std::make_unique<TaskStateMachine>(task_config, selector_, *contact_, gripper, q_home, place.q);

  // The methods differ in their motion: the MPC, RMPflow, or the task-space attractor.
  motion_ = makeMotionStack(config, method.motion, chain, collision, q_home, robot.period(), seed, threading);
  obstacles_.table = scene.table;
  obstacles_.camera = scene.camera;

  ms_selection_ = &compute_ms_["grasp_selection"];
  ms_task_ = &compute_ms_["task"];
  ms_motion_ = &compute_ms_[std::string("motion_") + motionName(method.motion)];
}

HandoverPipeline::~HandoverPipeline() = default;

void HandoverPipeline::reserveComputeTimes(size_t calls) {
  for (auto& [module, samples] : compute_ms_) samples.reserve(calls);
}

void HandoverPipeline::onHand(const HandObservation& hand) {
  task_->onHand(hand);
  // A lost hand keeps its last known place as the obstacle; an older observation changes nothing.
  if (hand.tracked && hand.time > hand_time_) {
    obstacles_.hand = handObstacle(hand, config_.hand);
    hand_time_ = hand.time;
  }
}

void HandoverPipeline::onGrasps(double t, const std::vector<GraspCandidate>& grasps) {
  ScopedTimer timer(*ms_selection_);
  task_->onGrasps(t, grasps);
}

ReturnType HandoverPipeline::update(const RobotState& state) {
  // From the robot's commanded state: at the start, and after a refused command, when the robot holds
  // still at its last accepted setpoint (planning on from the refused motion would be refused again).
  if (!started_ || state.command_rejected) {
    motion_.policy->reset(state);
    started_ = true;
  }
  {
    ScopedTimer timer(*ms_task_);
    request_ = task_->update(state);
  }
  JointVelocities command;
  {
    ScopedTimer timer(*ms_motion_);
    command = motion_.policy->update(state, request_, obstacles_);
  }
  if (motion_.policy->goalsUnreachable()) task_->giveUpOnTarget(state.time, "no configuration reaches it");
  return robot_.write(command);
}

}  // namespace handover
