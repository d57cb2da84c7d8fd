#pragma once
// The paper's task model (section "Task Model"): Wait, Approach, Grasp (blocking), Drop.
//
// Wait:     at home until a hand is tracked inside the workspace, nearly still, with grasps on its object.
// Approach: toward the standoff 15 cm back from the selected grasp along its approach axis, re-targeted
//           whenever grasps update (or toward all standoffs at once, for the goal-set method). Back to
//           Wait if the hand leaves the workspace or is lost. An approach that stops getting closer gives
//           up on its grasp for a while (another grasp is selected).
// Grasp:    blocking: a straight line forward to the grasp, stopped early by the contact detector; close
//           the gripper; pause; a straight line back to the standoff. Fingers closer than missed_width
//           mean a missed grasp: open and Approach again.
// Drop:     joint-space goal to the place configuration, open the gripper, home; then Done.
//
// It reads the robot through RobotState and the gripper through the Gripper interface, and says how to
// move through a MotionRequest; the caller's motion policy (MPC or the reactive baseline) executes it.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "controller/common/config_fields.h"
#include "controller/robot/gripper.h"
#include "controller/robot/robot_state.h"
#include "controller/task/contact_detector.h"
#include "controller/motion/motion_request.h"
#include "controller/task/grasp_selector.h"
#include "perception/hand_observation.h"

namespace handover {

enum class TaskState { kWait, kApproach, kGraspForward, kGraspClose, kGraspRetreat, kDropLift, kDropToPlace, kDropOpen, kDropHome, kDone };
const char* taskStateName(TaskState s);

struct TaskConfig {
  double standoff_m = 0.15;
  Eigen::Vector3d workspace_min{0.15, -0.65, 0.02};  // where a presented hand counts (base frame, m)
  Eigen::Vector3d workspace_max{0.85, 0.65, 0.80};
  double still_radius = 0.03;       // m: the hand counts as still while it stays this close ...
  double still_time = 0.3;          // s ... for this long (robust to tracking noise, unlike a speed)
  double hand_lost_s = 0.5;         // s without tracking before Approach gives up
  double standoff_position = 0.03;  // m and deg: the standoff counts as reached
  double standoff_angle_deg = 20;  // the straight line in corrects the rest
  double grasp_position = 0.008;    // m and deg: the grasp pose counts as reached
  double grasp_angle_deg = 6;
  double line_speed = 0.12;         // m/s along the straight lines of Grasp
  double close_speed = 0.1, close_force = 40;  // m/s, N
  // Held still this long after the grasp ends (the fingers stopped for the gripper's stall time): the
  // human lets go 0.1 s after both fingers touch, and a retreat before that pulls the object out.
  double hold_after_close_s = 0.1;
  double approach_stall_s = 2.5;    // an approach that gets no closer (1 cm, counting 0.2 m per rad) in this
  double avoid_grasp_s = 5.0;       // long gives up on that grasp, which is then passed over for this long
  double stall_s = 1.0;             // a straight line that gains less than 1 mm in this long has stalled:
                                    // going in, close there; coming back, done if 5 cm clear of the grasp
  // Going in, a stall farther than this from the grasp with no contact detected backs out without closing
  // and gives that grasp up (the line cannot reach it: a joint at its limit, measured; closing there
  // grabs at whatever is beside the gripper, the human's fingers in a vision episode; README). 0: close
  // wherever the line stalls. Closes 4.4 cm short still held the pepper bottle by its cap.
  double stall_back_out_m = 0.06;
  double missed_width = 0.004;      // m
  double grasp_smoothing = 0.7;     // weight of the previous estimate when the selected grasp is seen again
  double grasp_smoothing_gate = 0.02;  // m (plus 0.043 m per rad): a grasp seen farther than this from its
                                       // estimate has moved (the hand carries it): taken as seen, not averaged
  bool goal_set = false;            // approach all standoffs at once (mpc-goalset)
  int max_goal_set = 8;
  // Goal-set grasps closer than this (m) to a better one are dropped: MPPI's weighted mean of particles
  // heading for two near-equal goals lands between them. Each kept grasp enters with both its flips.
  double goal_set_separation = 0.06;
  Eigen::Vector3d place_position{0.30, -0.45, 0.30};  // TCP, pointing down, above the table beside the robot
  // Holding the object lower than this (m, TCP), the robot first lifts it straight up to this height: the
  // joint-space way to the place pose from a low grasp swept the object through the table.
  double lift_to_z = 0.25;
  double held_clearance = 0.2;   // m: carrying it to the place pose, the TCP keeps this far from the table
  double joint_goal_tolerance = 0.06;  // rad, max over joints
  double open_width = 0.08;
};
void fields(ConfigFields& f, TaskConfig& c);

struct TaskTimes {             // s of robot time when each first happened, -1 if not yet
  double approach_started = -1;
  double standoff_reached = -1;      // the latest attempt's
  double closing_started = -1;       // the latest attempt's
  double retreat_done = -1;          // holding the object, back at the standoff
  double placed = -1;                // the gripper starts opening at the place pose
  double done = -1;
};

class TaskStateMachine {
 public:
  // Home and place configurations are given in joint space (place: q for place_position, by IK).
  TaskStateMachine(const TaskConfig& config, GraspSelector& selector, ContactDetector& contact, Gripper& gripper,
                   const Vec7& q_home, const Vec7& q_place);

  // New grasps from the grasp source (5 Hz); selection happens here.
  void onGrasps(double t, const std::vector<GraspCandidate>& grasps);
  void onHand(const HandObservation& hand);
  // One robot period: returns the motion for this period.
  MotionRequest update(const RobotState& robot);
  // In Approach: drop the target (with the goal set, every goal) for avoid_grasp_s, as the stall watch does;
  // `why` goes to the log. Elsewhere nothing.
  void giveUpOnTarget(double t, const std::string& why);

  TaskState state() const { return state_; }
  int graspAttempts() const { return attempts_; }
  const TaskTimes& times() const { return times_; }
  const std::optional<GraspCandidate>& target() const { return target_; }
  // Seconds the hand has been presented (still, in the workspace) with no usable grasp; 0 otherwise.
  double presentedWithoutGrasp(double t) const;
  const std::string& log() const { return log_; }

 private:
  void enter(TaskState s, double t);
  void logAt(double t, const std::string& what);  // one line of the task log, stamped with t
  bool handPresented(double t) const;
  bool reached(const Pose& T, const Pose& goal, double position, double angle_deg) const;
  bool lineStalled(double t, double distance);

  TaskConfig config_;
  GraspSelector& selector_;
  ContactDetector& contact_;
  Gripper& gripper_;
  Vec7 q_home_, q_place_;

  TaskState state_ = TaskState::kWait;
  double entered_at_ = 0;
  double closed_at_ = -1;  // when the gripper reported its grasp done, in GraspClose
  int attempts_ = 0;
  TaskTimes times_;
  std::string log_;

  HandObservation hand_;
  std::deque<HandObservation> recent_;  // tracked, inside the workspace, newest last
  double still_since_ = -1;
  std::vector<GraspCandidate> ranked_;          // latest usable grasps, best first
  std::optional<GraspCandidate> target_;        // the grasp being approached or executed
  double no_grasp_since_ = -1;
  bool backing_out_ = false;  // GraspRetreat without having closed: Approach again at the standoff
  Pose grasp_pose_, standoff_pose_;             // frozen for the blocking Grasp
  Pose lift_pose_;                              // Drop: straight up from the end of the retreat
  double best_line_distance_ = 0, line_progress_at_ = 0;  // the straight line's stall watch
  double best_approach_distance_ = 1e9, approach_progress_at_ = 0;  // the approach's stall watch
  std::vector<std::pair<int, double>> avoided_;  // grasp ids given up on, until when
};

}  // namespace handover
