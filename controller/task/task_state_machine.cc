#include "controller/task/task_state_machine.h"

#include <algorithm>
#include <cmath>

#include "controller/geometry/pose_distance.h"

namespace handover {
namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180;
std::string centimetres(double m) { return std::to_string(100 * m).substr(0, 4) + " cm"; }
}

const char* taskStateName(TaskState s) {
  switch (s) {
    case TaskState::kWait: return "wait";
    case TaskState::kApproach: return "approach";
    case TaskState::kGraspForward: return "grasp_forward";
    case TaskState::kGraspClose: return "grasp_close";
    case TaskState::kGraspRetreat: return "grasp_retreat";
    case TaskState::kDropLift: return "drop_lift";
    case TaskState::kDropToPlace: return "drop_to_place";
    case TaskState::kDropOpen: return "drop_open";
    case TaskState::kDropHome: return "drop_home";
    case TaskState::kDone: return "done";
  }
  return "?";
}

void fields(ConfigFields& f, TaskConfig& c) {
  f.field("standoff_m", c.standoff_m, 0.02, 0.5);
  f.field("workspace_min", c.workspace_min, -10, 10);
  f.field("workspace_max", c.workspace_max, -10, 10);
  f.field("still_radius", c.still_radius, 0.001, 0.5);
  f.field("still_time", c.still_time, 0, 10);
  f.field("hand_lost_s", c.hand_lost_s, 0.01, 10);
  f.field("standoff_position", c.standoff_position, 0.001, 0.2);
  f.field("standoff_angle_deg", c.standoff_angle_deg, 0.1, 90);
  f.field("grasp_position", c.grasp_position, 0.001, 0.1);
  f.field("grasp_angle_deg", c.grasp_angle_deg, 0.1, 90);
  f.field("line_speed", c.line_speed, 0.01, 1);
  f.field("close_speed", c.close_speed, 0.01, 0.2);
  f.field("close_force", c.close_force, 1, 100);
  f.field("hold_after_close_s", c.hold_after_close_s, 0, 5);
  f.field("stall_s", c.stall_s, 0.1, 10);
  f.field("stall_back_out_m", c.stall_back_out_m, 0, 1);
  f.field("approach_stall_s", c.approach_stall_s, 0.1, 60);
  f.field("avoid_grasp_s", c.avoid_grasp_s, 0, 60);
  f.field("missed_width", c.missed_width, 0, 0.08);
  f.field("grasp_smoothing", c.grasp_smoothing, 0, 0.99);
  f.field("grasp_smoothing_gate", c.grasp_smoothing_gate, 0, 1);
  f.field("max_goal_set", c.max_goal_set, 1, 64);
  f.field("goal_set_separation", c.goal_set_separation, 0, 1);
  f.field("place_position", c.place_position, -2, 2);
  f.field("lift_to_z", c.lift_to_z, 0, 1);
  f.field("held_clearance", c.held_clearance, 0, 0.5);
  f.field("joint_goal_tolerance", c.joint_goal_tolerance, 1e-4, 1);
  f.field("open_width", c.open_width, 0.01, 0.08);
  f.require((c.workspace_min.array() < c.workspace_max.array()).all(), "workspace_min", "must be below workspace_max");
}

TaskStateMachine::TaskStateMachine(const TaskConfig& config, GraspSelector& selector, ContactDetector& contact,
                                   Gripper& gripper, const Vec7& q_home, const Vec7& q_place)
    : config_(config), selector_(selector), contact_(contact), gripper_(gripper), q_home_(q_home), q_place_(q_place) {}

void TaskStateMachine::logAt(double t, const std::string& what) { log_ += std::to_string(t).substr(0, 6) + " " + what + "\n"; }

void TaskStateMachine::enter(TaskState s, double t) {
  logAt(t, taskStateName(s));
  state_ = s;
  entered_at_ = t;
  best_line_distance_ = 1e9;
  line_progress_at_ = t;
  best_approach_distance_ = 1e9;
  approach_progress_at_ = t;
}

bool TaskStateMachine::reached(const Pose& T, const Pose& goal, double position, double angle_deg) const {
  return (T.translation() - goal.translation()).norm() < position &&
         Eigen::AngleAxisd(T.linear().transpose() * goal.linear()).angle() < angle_deg * kDegToRad;
}

bool TaskStateMachine::lineStalled(double t, double distance) {
  if (distance < best_line_distance_ - 0.001) {
    best_line_distance_ = distance;
    line_progress_at_ = t;
  }
  return t - line_progress_at_ > config_.stall_s;
}

void TaskStateMachine::onHand(const HandObservation& hand) {
  // A dropout changes nothing: the last tracked hand stands, for hand_lost_s.
  if (hand.time <= hand_.time || !hand.tracked) return;
  hand_ = hand;
  const bool inside = (hand.p_base_hand.array() >= config_.workspace_min.array()).all() &&
                      (hand.p_base_hand.array() <= config_.workspace_max.array()).all();
  if (!inside) {
    recent_.clear();
    still_since_ = -1;
    return;
  }
  recent_.push_back(hand);
  // Still since the oldest observation that, with all later ones, lies within still_radius of this one.
  still_since_ = hand.time;
  for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
    if ((it->p_base_hand - hand.p_base_hand).norm() > config_.still_radius) break;
    still_since_ = it->time;
  }
  while (recent_.size() > 1 && recent_.front().time < still_since_) recent_.pop_front();
}

bool TaskStateMachine::handPresented(double t) const {
  return !recent_.empty() && hand_.time - still_since_ >= config_.still_time && t - hand_.time < config_.hand_lost_s;
}

void TaskStateMachine::onGrasps(double t, const std::vector<GraspCandidate>& all) {
  if (state_ != TaskState::kWait && state_ != TaskState::kApproach) return;  // Grasp is blocking
  avoided_.erase(std::remove_if(avoided_.begin(), avoided_.end(), [&](const auto& a) { return a.second < t; }), avoided_.end());
  std::vector<GraspCandidate> grasps;
  for (const GraspCandidate& g : all)
    if (std::none_of(avoided_.begin(), avoided_.end(), [&](const auto& a) { return a.first == g.id; })) grasps.push_back(g);
  if (config_.goal_set) {
    ranked_.clear();
    for (const GraspCandidate& g : selector_.ranked(grasps)) {
      if (static_cast<int>(ranked_.size()) >= config_.max_goal_set) break;
      bool distinct = true;
      for (const GraspCandidate& kept : ranked_)
        distinct = distinct && (g.T_base_grasp.translation() - kept.T_base_grasp.translation()).norm() >= config_.goal_set_separation;
      if (distinct) ranked_.push_back(g);
    }
    target_ = ranked_.empty() ? std::nullopt : std::optional<GraspCandidate>(ranked_.front());
  } else {
    const std::optional<GraspCandidate> previous = target_;
    target_ = selector_.select(grasps);
    // Temporal consistency: the same grasp seen again is a new noisy estimate of one pose; filter it,
    // unless it has moved beyond the noise (averaging would leave the estimate behind a moving object).
    if (target_ && previous && previous->id == target_->id &&
        poseDistance(previous->T_base_grasp, target_->T_base_grasp, kGraspRotationWeight) <= config_.grasp_smoothing_gate) {
      const double a = config_.grasp_smoothing;
      Pose& T = target_->T_base_grasp;
      T.translation() = a * previous->T_base_grasp.translation() + (1 - a) * T.translation();
      T.linear() = Eigen::Quaterniond(previous->T_base_grasp.linear())
                       .slerp(1 - a, Eigen::Quaterniond(T.linear()))
                       .normalized()
                       .toRotationMatrix();
    }
  }
  if (target_) no_grasp_since_ = -1;
  else if (no_grasp_since_ < 0) no_grasp_since_ = t;
}

void TaskStateMachine::giveUpOnTarget(double t, const std::string& why) {
  if (state_ != TaskState::kApproach || !target_) return;
  for (const GraspCandidate& g : config_.goal_set ? ranked_ : std::vector<GraspCandidate>{*target_})
    avoided_.emplace_back(g.id, t + config_.avoid_grasp_s);
  logAt(t, "gives up on grasp " + std::to_string(target_->id) + ": " + why);
  target_.reset();
  if (config_.goal_set) ranked_.clear();
  selector_.reset();
  best_approach_distance_ = 1e9;
  approach_progress_at_ = t;
}

double TaskStateMachine::presentedWithoutGrasp(double t) const {
  return handPresented(t) && no_grasp_since_ >= 0 ? t - no_grasp_since_ : 0.0;
}

MotionRequest TaskStateMachine::update(const RobotState& robot) {
  const double t = robot.time;
  const Pose& T = robot.O_T_EE;
  MotionRequest m;
  auto jointGoal = [&](const Vec7& q) {
    m.kind = MotionRequest::Kind::kJointGoal;
    m.q_goal = q;
    return (robot.q - q).cwiseAbs().maxCoeff() < config_.joint_goal_tolerance &&
           robot.dq.cwiseAbs().maxCoeff() < 0.05;
  };
  auto line = [&](const Pose& goal) {
    m.kind = MotionRequest::Kind::kLine;
    m.tcp_goals = {goal};
    m.avoid_hand = false;
  };

  switch (state_) {
    case TaskState::kWait:
      jointGoal(q_home_);
      if (handPresented(t) && target_) {
        if (times_.approach_started < 0) times_.approach_started = t;
        enter(TaskState::kApproach, t);
      }
      break;

    case TaskState::kApproach: {
      const bool inside = hand_.tracked && (hand_.p_base_hand.array() >= config_.workspace_min.array()).all() &&
                          (hand_.p_base_hand.array() <= config_.workspace_max.array()).all();
      if (!inside || t - hand_.time > config_.hand_lost_s) {
        enter(TaskState::kWait, t);
        jointGoal(q_home_);
        break;
      }
      if (!target_) break;  // hold until grasps come back
      m.kind = MotionRequest::Kind::kPoseGoals;
      // Each grasp with both its flips: the same grasp for a parallel gripper, so the arm may take
      // whichever its wrist reaches more easily.
      std::vector<GraspCandidate> goals;
      for (const GraspCandidate& g : config_.goal_set ? ranked_ : std::vector<GraspCandidate>{*target_}) {
        goals.push_back(g);
        goals.push_back({flippedGrasp(g.T_base_grasp), g.score, g.id, g.width});
      }
      const GraspCandidate* reached_grasp = nullptr;
      for (const GraspCandidate& g : goals) {
        const Pose standoff = standoffPose(g.T_base_grasp, config_.standoff_m);
        m.tcp_goals.push_back(standoff);
        if (!reached_grasp && reached(T, standoff, config_.standoff_position, config_.standoff_angle_deg)) reached_grasp = &g;
      }
      // Stall watch: the nearest goal by position plus 0.2 m per rad.
      double nearest = 1e9;
      for (const Pose& goal : m.tcp_goals) nearest = std::min(nearest, poseDistance(T, goal, 0.2));
      if (nearest < best_approach_distance_ - 0.01) {
        best_approach_distance_ = nearest;
        approach_progress_at_ = t;
      }
      if (!reached_grasp && t - approach_progress_at_ > config_.approach_stall_s) {
        giveUpOnTarget(t, "no closer in " + std::to_string(config_.approach_stall_s).substr(0, 4) + " s");
        break;
      }
      if (reached_grasp) {
        target_ = *reached_grasp;
        grasp_pose_ = reached_grasp->T_base_grasp;
        standoff_pose_ = standoffPose(grasp_pose_, config_.standoff_m);
        ++attempts_;
        times_.standoff_reached = t;
        contact_.reset(robot);
        enter(TaskState::kGraspForward, t);
      }
      break;
    }

    case TaskState::kGraspForward: {
      line(grasp_pose_);
      const double short_of = (T.translation() - grasp_pose_.translation()).norm();
      const bool contact = contact_.update(robot);
      const bool at_grasp = reached(T, grasp_pose_, config_.grasp_position, config_.grasp_angle_deg);
      const bool stalled = lineStalled(t, short_of);
      if (!contact && !at_grasp && stalled && config_.stall_back_out_m > 0 && short_of > config_.stall_back_out_m) {
        logAt(t, "line stalled " + centimetres(short_of) + " short of grasp " + std::to_string(target_ ? target_->id : -1) +
                     ": backs out");
        if (target_) avoided_.emplace_back(target_->id, t + config_.avoid_grasp_s);
        backing_out_ = true;
        enter(TaskState::kGraspRetreat, t);
        break;
      }
      if (contact || at_grasp || stalled) {
        logAt(t, std::string("closes: ") + (contact ? "contact" : at_grasp ? "at the grasp" : "line stalled") + ", " +
                     centimetres(short_of) + " short");
        gripper_.grasp(0.0, config_.close_speed, config_.close_force, 0.0, config_.open_width);
        times_.closing_started = t;
        closed_at_ = -1;
        enter(TaskState::kGraspClose, t);
        m.kind = MotionRequest::Kind::kHold;
      }
      break;
    }

    case TaskState::kGraspClose:
      if (gripper_.readOnce().busy) {
        closed_at_ = -1;
      } else {
        if (closed_at_ < 0) closed_at_ = t;
        if (t - closed_at_ >= config_.hold_after_close_s) enter(TaskState::kGraspRetreat, t);
      }
      break;

    case TaskState::kGraspRetreat: {
      line(standoff_pose_);
      const bool stalled_clear = lineStalled(t, (T.translation() - standoff_pose_.translation()).norm()) &&
                                 (T.translation() - grasp_pose_.translation()).norm() > 0.05;
      if (stalled_clear || reached(T, standoff_pose_, config_.standoff_position, config_.standoff_angle_deg)) {
        if (backing_out_ || gripper_.readOnce().width < config_.missed_width) {
          if (!backing_out_) gripper_.move(config_.open_width, config_.close_speed);
          backing_out_ = false;
          target_.reset();
          enter(TaskState::kApproach, t);
        } else {
          times_.retreat_done = t;
          lift_pose_ = T;
          lift_pose_.translation().z() = std::max(T.translation().z(), config_.lift_to_z);
          enter(T.translation().z() < config_.lift_to_z - 0.01 ? TaskState::kDropLift : TaskState::kDropToPlace, t);
        }
      }
      break;
    }

    case TaskState::kDropLift:
      line(lift_pose_);
      if (lineStalled(t, (T.translation() - lift_pose_.translation()).norm()) ||
          (T.translation() - lift_pose_.translation()).norm() < 0.01)
        enter(TaskState::kDropToPlace, t);
      break;

    case TaskState::kDropToPlace:
      m.held_radius = config_.held_clearance;
      if (jointGoal(q_place_)) {
        gripper_.move(config_.open_width, config_.close_speed);
        times_.placed = t;
        enter(TaskState::kDropOpen, t);
        m.kind = MotionRequest::Kind::kHold;
      }
      break;

    case TaskState::kDropOpen:
      if (!gripper_.readOnce().busy) enter(TaskState::kDropHome, t);
      break;

    case TaskState::kDropHome:
      if (jointGoal(q_home_)) {
        times_.done = t;
        enter(TaskState::kDone, t);
      }
      break;

    case TaskState::kDone:
      jointGoal(q_home_);
      break;
  }
  return m;
}

}  // namespace handover
