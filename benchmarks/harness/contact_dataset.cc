#include "benchmarks/harness/contact_dataset.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <thread>

#include "controller/kinematics/inverse_kinematics.h"
#include "controller/pipeline/hand_obstacle_model.h"
#include "controller/pipeline/motion_stack.h"
#include "controller/robot/panda_constants.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/scene_obstacles.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/oracle/antipodal_grasps.h"
#include "sim/oracle/open_gripper_clearance.h"
#include "sim/oracle/oracle_perception.h"
#include "sim/scenario/shape_distance.h"

namespace handover {
namespace {

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

struct TrialOutput {
  bool ran = false;  // false: no grasp of the drawn scenario had a reachable standoff
  ContactTrial trial;
  std::vector<ContactSample> samples;
};

// A grasp the oracle would offer, its standoff, and where on the approach axis farther back the arm
// starts (it comes in from there as the Approach would, without crossing the hand).
struct Start {
  Pose grasp, standoff;
  Vec7 q_start;
};
bool drawStart(const Scenario& s, const KinematicChain& chain, double standoff_m, double run_up_m, std::mt19937_64& rng,
               Start& out) {
  const OracleGraspConfig oracle;
  const std::vector<ObjectGrasp> grasps = sampleAntipodalGrasps(s.object, {}, oracle.sampling);
  const OpenGripperClearance clearance(oracle.limits());
  const PosedHand hand(s.hand.posed(s.holdingWay().grip));
  const Pose T_object = s.T_world_object(), T_palm_base = s.T_world_palm().inverse();
  std::vector<Pose> offered;
  for (const ObjectGrasp& g : grasps)
    if (clearance.accepts(T_object * g.T_object_tcp, T_palm_base, hand)) offered.push_back(T_object * g.T_object_tcp);
  std::shuffle(offered.begin(), offered.end(), rng);
  for (size_t i = 0; i < offered.size() && i < 8; ++i) {
    Pose standoff = offered[i], from = offered[i];
    standoff.translation() -= standoff_m * offered[i].linear().col(2);
    from.translation() -= (standoff_m + run_up_m) * offered[i].linear().col(2);
    const IkResult at = solveIk(chain, standoff, pandaHome());
    if (!at.converged) continue;
    const IkResult back = solveIk(chain, from, at.q);
    if (!back.converged || (back.q - at.q).cwiseAbs().maxCoeff() > 1.0) continue;  // the same branch of the arm
    out = {offered[i], standoff, back.q};
    return true;
  }
  return false;
}

TrialOutput runTrial(int index, const ContactDatasetOptions& o, const KinematicChain& chain, const CollisionModel& collision,
                     const std::vector<Scenario>& pool) {
  std::mt19937_64 rng(mix(o.seed * 1000003ull + static_cast<std::uint64_t>(index)));
  std::uniform_real_distribution<double> u(0, 1);
  auto range = [&](double a, double b) { return a + (b - a) * u(rng); };
  TrialOutput out;
  Scenario s = pool[static_cast<size_t>(u(rng) * pool.size()) % pool.size()];
  s.rotate_deg = 0;
  s.tremor_m *= range(0.5, 2.0);
  s.release_contact_s = 1e3;  // the gripper never closes here: the human keeps the object
  ContactTrial& t = out.trial;
  t.trial = index;
  t.scenario = s.name;
  t.push = u(rng) < 0.4;
  if (t.push) {
    s.push_distance_m = range(0.01, 0.04);
    s.push_duration_s = range(0.15, 0.5);
  } else {
    s.push_distance_m = 0;
  }
  t.pull = u(rng) < 0.2;
  t.back_out = u(rng) < 0.35;
  t.off_centre = u(rng) < 0.5;
  t.line_speed = range(0.04, 0.15);
  t.depth = range(-0.03, 0.07);  // the pads straddle the object at 0: the palm meets it a few cm on
  const double standoff_m = range(0.05, 0.15), run_up_m = range(0.08, 0.25), wait_s = u(rng) < 0.5 ? 0.0 : range(0.0, 0.4), hold_s = range(0.2, 0.8);
  const double pull_fraction = range(0.3, 1.2);
  const Eigen::Vector3d lateral_draw(range(-1, 1), range(-1, 1), range(-1, 1));
  const double lateral_m = range(0.01, 0.04);
  Start start;
  if (!drawStart(s, chain, standoff_m, run_up_m, rng, start)) return out;
  out.ran = true;
  const double lead_s = range(0.3, 1.2);  // the move starts this long before the human is in place
  t.moving_start = o.moving_start > 0 && u(rng) < o.moving_start;
  Motion arrival = Motion::attractor;
  if (t.moving_start && o.method_arrival > 0 && u(rng) < o.method_arrival) arrival = u(rng) < 0.5 ? Motion::mpc : Motion::rmpflow;
  t.arrival = motionName(arrival);
  const bool from_home = arrival != Motion::attractor;
  const Vec7 q_start = from_home ? pandaHome() : start.q_start;

  auto handover = HandoverWorld::create(s);
  World& world = handover->world();
  SimRobotConfig robot_config;
  robot_config.q_initial = q_start;
  SimRobot robot(world, chain, robot_config);
  robot.configure();
  robot.activate();
  const double dt = robot.period();
  // The line and the holds are the attractor's (every method's); the approach is the drawn arrival's.
  PipelineConfig motion_config = o.motion;
  motion_config.reactive.line_speed = t.line_speed;
  MotionStack motion = makeMotionStack(motion_config, arrival, chain, collision, q_start, dt, rng());
  MotionPolicy& policy = *motion.policy;
  MotionObstacles obstacles;  // a method's approach keeps off the hand and the table; the attractor's none
  std::optional<OracleHandTracker> tracker;
  if (from_home) {
    obstacles.table = boxObstacleFromGeom(world, "table_top");
    obstacles.camera = SceneConfig{}.camera.position;
    tracker.emplace(*handover, 0.0, rng());
  }
  ForceThresholdContact threshold(o.threshold);
  ContactWindow window(o.window, o.period_s);
  const HandoverMonitor& monitor = handover->monitor();
  RobotState state;
  robot.read(state);
  policy.reset(state);

  // The line's end: the grasp pose moved along its approach by the drawn depth, and off centre across it.
  const Eigen::Vector3d approach = start.grasp.linear().col(2);
  Pose line_end = start.grasp;
  line_end.translation() += t.depth * approach;
  if (t.off_centre) {
    const Eigen::Vector3d across = lateral_draw - lateral_draw.dot(approach) * approach;
    if (across.norm() > 1e-6) line_end.translation() += lateral_m * across.normalized();
  }
  const double line_m = (line_end.translation() - start.standoff.translation()).norm();
  const double line_cap_s = line_m / t.line_speed + 0.6;  // the back-out's; the line in's is set where it starts
  const double arrive = handover->human().motion().handoverPoseTime();
  const double move_from = t.moving_start ? arrive : std::max(0.0, arrive - lead_s);
  // The Grasp state's standoff tolerance (the task's).
  const TaskConfig& task = o.motion.task;
  auto atStandoffTolerance = [&](const RobotState& st) {
    const double angle = Eigen::AngleAxisd(st.O_T_EE.linear().transpose() * start.standoff.linear()).angle();
    return (st.O_T_EE.translation() - start.standoff.translation()).norm() < task.standoff_position &&
           angle < task.standoff_angle_deg * M_PI / 180.0;
  };

  enum class Phase { kHome, kMove, kWait, kLine, kHold, kBackOut, kDone } phase = Phase::kHome;
  double phase_start = 0, reset_time = -1, pull_at = -1, last_touch = -1e9, next_track = 0;
  long windows_seen = 0;
  double line_in_cap_s = 0;
  auto enter = [&](Phase p, double now) {
    phase = p;
    phase_start = now;
    // The line in may start a few cm short of the standoff (a moving start): its time for its length.
    if (p == Phase::kLine) line_in_cap_s = (state.O_T_EE.translation() - line_end.translation()).norm() / t.line_speed + 0.6;
  };
  MotionRequest request;
  const double trial_cap = 30.0;
  while (phase != Phase::kDone && world.time() < trial_cap) {
    robot.read(state);
    const double now = state.time;
    request.avoid_hand = from_home;  // as the task's: not on its straight lines
    switch (phase) {
      case Phase::kHome:
        request.kind = MotionRequest::Kind::kHold;
        if (now >= move_from) enter(Phase::kMove, now);
        break;
      case Phase::kMove:
        // The drawn arrival: the attractor the Approach's baseline uses (accelerating, in free space), or a
        // method's approach from home around the hand and the table.
        request.kind = MotionRequest::Kind::kPoseGoals;
        request.tcp_goals = {start.standoff};
        {
          const bool moving = t.moving_start && atStandoffTolerance(state);
          const bool settled = ((state.O_T_EE.translation() - start.standoff.translation()).norm() < 0.005 && now >= arrive) ||
                               now - phase_start > (from_home ? 8.0 : 3.0);
          // A method's approach that never came within the tolerance is not the arrival asked for.
          if (settled && !moving && from_home) return TrialOutput{};
          if (moving || settled) {
            t.moving_start = moving;  // one that never came within the tolerance started from rest after all
            reset_time = now;
            threshold.reset(state);
            if (moving && t.pull) pull_at = now + pull_fraction * (line_m / t.line_speed);
            enter(moving ? Phase::kLine : Phase::kWait, now);
          }
        }
        break;
      case Phase::kWait:
        request.kind = MotionRequest::Kind::kHold;
        if (now - phase_start >= wait_s) {
          if (t.pull) pull_at = now + pull_fraction * (line_m / t.line_speed);
          enter(Phase::kLine, now);
        }
        break;
      case Phase::kLine:
        request.kind = MotionRequest::Kind::kLine;
        request.avoid_hand = false;
        request.tcp_goals = {line_end};
        if ((state.O_T_EE.translation() - line_end.translation()).norm() < 0.003 || now - phase_start > line_in_cap_s) enter(Phase::kHold, now);
        break;
      case Phase::kHold:
        request.kind = MotionRequest::Kind::kHold;
        if (now - phase_start >= hold_s) enter(t.back_out ? Phase::kBackOut : Phase::kDone, now);
        break;
      case Phase::kBackOut:
        request.kind = MotionRequest::Kind::kLine;
        request.avoid_hand = false;
        request.tcp_goals = {start.standoff};
        if ((state.O_T_EE.translation() - start.standoff.translation()).norm() < 0.003 || now - phase_start > line_cap_s)
          enter(Phase::kDone, now);
        break;
      case Phase::kDone: break;
    }
    if (tracker && now >= next_track) {  // body tracking's rate
      obstacles.hand = handObstacle(tracker->observe(now), o.motion.hand);
      next_track = now + 1.0 / 15;
    }
    if (pull_at >= 0 && now >= pull_at) {
      handover->human().motion().startRetreat(now);
      pull_at = -1;
    }
    // Whatever the arm touches: the object, the human, or the table it was pushed into.
    const bool touching = monitor.robotTouchesObject() || monitor.robotTouchesHuman() || monitor.robotTouchesSupport();
    if (touching) last_touch = now;
    bool fired = false;
    if (reset_time >= 0) {
      fired = threshold.update(state);
      if (now == reset_time) t.contact_at_reset = touching;
      if (touching && t.onset < 0 && !t.contact_at_reset) t.onset = now - reset_time;
      if (fired && t.threshold_fired < 0) t.threshold_fired = now - reset_time;
    }
    const double span_start = now - (o.window - 1) * o.period_s;  // the oldest sample's time, once the window is full
    const bool soon_after_reset = reset_time >= 0 && span_start >= reset_time - 1e-9 && span_start < reset_time + o.line_start_s - 1e-9;
    if (phase != Phase::kHome && window.add(state) && window.full() && (windows_seen++ % std::max(1, o.stride) == 0 || soon_after_reset)) {
      ContactSample sample;
      sample.window.resize(static_cast<size_t>(o.window) * kContactSignals);
      window.copyTo(sample.window.data());
      // The paper's label: a contact within the window's span (a touch that flickers is one event).
      sample.label = last_touch >= now - (o.window - 1) * o.period_s - 1e-9;
      sample.threshold = fired;
      sample.armed = reset_time >= 0 && span_start >= reset_time - 1e-9;
      sample.trial = index;
      sample.time = now;  // made relative to the reset below
      out.samples.push_back(std::move(sample));
    }
    robot.write(policy.update(state, request, obstacles));
    world.step();
  }
  for (ContactSample& sample : out.samples) sample.time -= reset_time;
  return out;
}

}  // namespace

ContactDataset makeContactDataset(const ContactDatasetOptions& o, const KinematicChain& chain, const CollisionModel& collision,
                                  const std::vector<Scenario>& pool) {
  ContactDataset data;
  if (pool.empty()) return data;
  const int jobs = std::max(1, o.jobs);
  int next = 0;
  size_t count = 0;
  // Trials in batches of `jobs`, kept in index order: the same trials whatever the number of jobs.
  while (count < static_cast<size_t>(o.samples)) {
    std::vector<TrialOutput> batch(jobs);
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back([&, j] { batch[j] = runTrial(next + j, o, chain, collision, pool); });
    for (std::thread& th : threads) th.join();
    next += jobs;
    for (TrialOutput& r : batch) {
      if (!r.ran || count >= static_cast<size_t>(o.samples)) continue;
      data.trials.push_back(r.trial);
      for (ContactSample& s : r.samples) {
        if (count >= static_cast<size_t>(o.samples)) break;
        data.samples.push_back(std::move(s));
        ++count;
      }
    }
    if (next > 100000) break;  // no scenario of the pool gives a trial
  }
  return data;
}

std::string contactDatasetCsv(const ContactDataset& data) {
  static const char* names[kContactSignals] = {"dq1", "dq2", "dq3", "dq4", "dq5", "dq6", "dq7", "tau1", "tau2", "tau3",
                                               "tau4", "tau5", "tau6", "tau7", "fx", "fy", "fz", "mx", "my", "mz"};
  std::ostringstream out;
  out.precision(7);
  out << "trial,time,label,threshold,armed";
  const int steps = data.samples.empty() ? 0 : static_cast<int>(data.samples.front().window.size()) / kContactSignals;
  for (int s = 0; s < steps; ++s)
    for (const char* n : names) out << ",s" << s << "_" << n;
  out << "\n";
  for (const ContactSample& s : data.samples) {
    out << s.trial << "," << s.time << "," << s.label << "," << s.threshold << "," << s.armed;
    for (float v : s.window) out << "," << v;
    out << "\n";
  }
  return out.str();
}

}  // namespace handover
