#pragma once
// Which way the MPC takes to its pose goals. MPPI descends the pose cost from where the arm is, over a
// 1.95 s horizon; a goal that no configuration near the arm's reaches inside the joint limits is a local
// minimum it cannot leave (measured, location_pepper_bottle_center_cap: 2 cm from the standoff and 57
// degrees off it with joints 4 and 6 at their limits; the nearest clear IK solution is 4.7 rad away and the
// pose cost rises from 99 to 176 on the straight joint line there). Every `check_period_s` the guide
// asks whether IK from the arm's configuration reaches some goal inside the limits clear of the table, and
// from there the grasp along the straight line in; when none does, it finds the nearest clear solution from seeded starts (GraspFeasibility) and
// the MPC heads there as a joint goal (its joint-goal cost, as for going home, with every collision cost)
// until within `arrive_rad` of it on every joint; then the pose goals again. Configurations clear of the
// hand (HandObstacle) and out of the camera's view of the hand (the occlusion capsule) are preferred. No configuration, or a detour that
// stops getting closer, makes the goals unreachable: the task gives them up.
// IK from the arm's configuration may reach a goal only by wandering radians away, where the MPC's
// descent does not follow (measured, location_pepper_bottle_right_cap seed 1: 1-2 cm from the standoff and
// 70-78 degrees off it for 20 s, IK's solution 2 rad away on joint 1): when the TCP's error to the
// nearest goal has stayed within `stall_progress` of itself for `stall_s` (neither fallen, nor risen as when
// the goals move away), the guide heads for the nearest clear solution as when none is reachable.
// With `line_check`: the MPC follows a detour's joint goal along the straight joint line, and the camera's
// view of the hand is a wall on it (the paper's constraint weight, 5000): of the nearest detours, the first
// whose line stays as clear of the hand and the view as its end is taken; when none is, the arm goes by the
// waypoint (home) first, if the way there is clear (measured, location_banana_right_below mpc-goalset seed
// 2 at 4fee92f: above the hand, every line crossed the view; the MPC held 0.32 rad from the detour for 2 s,
// the occlusion cost on the joint line 29666 against the joint goal's 612; by home it took the banana at
// 12.2 s). Off by default: on 27 held-out poses the same successes (5 of 108 episodes changed, mpc 0.15 s
// slower), and on vision location_pepper_bottle_center_cap mpc-goalset it lost seeds 1, 2 and 4 (seed 1
// cycled home and back; the MPC passes lines the check calls blocked).
#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "controller/common/config_fields.h"
#include "controller/motion/motion_policy.h"
#include "controller/task/grasp_feasibility.h"

namespace handover {

struct BranchGuideConfig {
  bool enabled = true;
  double check_period_s = 0.2; // between checks
  double arrive_rad = 0.3;     // max over joints: the pose goals take over this close to the configuration
  double detour_stall_s = 2.0; // a detour that gets no closer by progress_rad (max over joints) in this long
  double progress_rad = 0.05;  // is blocked: its goals are given up
  double limit_margin = 0.15;  // rad inside the joint limits (the MPC's joint-limit cost starts 5% inside)
  int random_seeds = 48;       // IK starts spread over the joint ranges (seeded)
  // A configuration this close to a goal reaches it: the task takes a standoff within 3 cm and 20 degrees.
  double position_tolerance = 0.02;  // m
  double angle_tolerance_deg = 10;
  // The pose goals stall: the TCP's error to the nearest goal, max(distance / position_tolerance, angle /
  // angle_tolerance_deg), above 1 and within (1 -+ stall_progress) of where it was stall_s ago.
  double stall_s = 2.0;  // a large value (up to 3600) turns the rule off
  double stall_progress = 0.1;
  // Detours ranked by whether their joint line crosses the hand or the camera's view of it, and by the
  // waypoint (setWaypoint: home) first when every one of the nearest does. Off: measured no better (below).
  bool line_check = false;
};
void fields(ConfigFields& f, BranchGuideConfig& c);

class BranchGuide {
 public:
  // `chain` and `collision` must outlive the guide. Each goal is a standoff `line_in_m` back from its grasp
  // (the task's standoff_m): the straight line in must be clear of the table too. With obstacles' camera
  // and `occlusion_radius` > 0, detours prefer standoffs out of the capsule from the camera to the hand.
  BranchGuide(const KinematicChain& chain, const CollisionModel& collision, const BranchGuideConfig& config,
              double line_in_m, double occlusion_radius);
  ~BranchGuide();
  // The real robot's loop: each check (IK from seeded starts, milliseconds) runs in the guide's own
  // thread and its outcome is applied at the first update after it finished; update() itself is then
  // cheap. Without it (the simulator, lockstep mocks) checks run inside update(), as measured.
  void setAsync();
  // A configuration clear of the hand and out of the camera's view (home): with `line_check`, a detour
  // whose straight joint line crosses the hand or the view, as every one of the nearest does, goes there
  // first.
  void setWaypoint(const Vec7& q) { waypoint_ = q; }

  void reset();
  // Each control period (time t): the configuration to head for, or nullopt to follow the pose goals.
  std::optional<Vec7> update(double t, const Vec7& q, const std::vector<Pose>& goals, const MotionObstacles& obstacles);
  int detours() const { return detours_; }  // how often a configuration was chosen
  int stalls() const { return stalls_; }    // how often the pose goals stalled (each then a detour, or unreachable)
  // The last update found no clear configuration at any goal, or a blocked detour (true for that update).
  bool unreachable() const { return unreachable_; }

 private:
  // A check's outcome: a goal reachable from where the guide heads (and from there the standoff), or the
  // best detour (none: unreachable).
  struct Decision {
    bool reachable = false, had_target = false;
    Vec7 q_standoff = Vec7::Zero();
    std::optional<Vec7> best;
  };
  Decision decide(const Vec7& q, const std::vector<Pose>& goals, const MotionObstacles& obstacles,
                  const std::optional<Vec7>& target, bool stalled) const;
  // The pose goals' progress: true when they stalled (then the tracking starts over).
  bool stalled(double t, const Vec7& q, const std::vector<Pose>& goals);
  void apply(const Decision& d, double t, const Vec7& q);
  enum : int { kCheckIdle, kCheckRequested, kCheckDone };
  // The check's request and outcome, owned by the loop in kCheckIdle and kCheckDone, by the guide's
  // thread in kCheckRequested.
  struct Async {
    std::atomic<int> state{kCheckIdle};
    std::atomic<bool> stop{false};
    Vec7 q = Vec7::Zero();
    std::vector<Pose> goals;
    MotionObstacles obstacles;
    std::optional<Vec7> from;
    bool stalled = false;
    Decision decision;
    std::thread thread;
  };
  void runAsync();

  BranchGuideConfig config_;
  const KinematicChain& chain_;
  GraspFeasibility feasibility_;
  double line_in_m_, occlusion_radius_;
  std::optional<Vec7> target_;
  std::optional<Vec7> waypoint_;
  bool to_waypoint_ = false;  // target_ is the waypoint: no checks until there
  static constexpr int kLineSamples = 8;  // along a detour's joint line
  static constexpr int kLinesTried = 8;   // the nearest detours whose lines are checked
  double checked_at_ = -1e9;
  double best_left_ = 0, progress_at_ = 0;  // the detour's progress
  int detours_ = 0, stalls_ = 0;
  double reference_error_ = 0, reference_at_ = 0;  // the stall watch's error and its time (0: not watching)
  bool pending_stall_ = false;                      // a stall not yet taken by a check
  bool unreachable_ = false;
  std::unique_ptr<Async> async_;
  bool discard_ = false;  // loop thread: the check in flight was asked before reset()
};

}  // namespace handover
