#include "controller/motion/branch_guide.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "controller/geometry/primitive_distance.h"

namespace handover {
namespace {

FeasibilityConfig searchConfig(const BranchGuideConfig& c) {
  FeasibilityConfig f;
  f.random_seeds = c.random_seeds;
  f.limit_margin = c.limit_margin;
  f.position_tolerance = c.position_tolerance;
  f.angle_tolerance_deg = c.angle_tolerance_deg;
  return f;
}

}  // namespace

void fields(ConfigFields& f, BranchGuideConfig& c) {
  f.field("enabled", c.enabled);
  f.field("check_period_s", c.check_period_s, 0.001, 10);
  f.field("arrive_rad", c.arrive_rad, 0.01, 3);
  f.field("detour_stall_s", c.detour_stall_s, 0.1, 60);
  f.field("progress_rad", c.progress_rad, 0, 1);
  f.field("limit_margin", c.limit_margin, 0, 0.5);
  f.field("random_seeds", c.random_seeds, 0, 10000);
  f.field("position_tolerance", c.position_tolerance, 1e-6, 0.1);
  f.field("angle_tolerance_deg", c.angle_tolerance_deg, 1e-3, 30);
  f.field("stall_s", c.stall_s, 0.1, 3600);
  f.field("stall_progress", c.stall_progress, 0.001, 1);
  f.field("line_check", c.line_check);
}

BranchGuide::BranchGuide(const KinematicChain& chain, const CollisionModel& collision, const BranchGuideConfig& config,
                         double line_in_m, double occlusion_radius)
    : config_(config), chain_(chain), feasibility_(chain, collision, searchConfig(config)), line_in_m_(line_in_m),
      occlusion_radius_(occlusion_radius) {}

void BranchGuide::reset() {
  target_.reset();
  to_waypoint_ = false;
  reference_error_ = 0;
  pending_stall_ = false;
  checked_at_ = -1e9;
  if (async_) {  // a check in flight was for the motion before: its outcome is dropped when it comes
    const int state = async_->state.load(std::memory_order_acquire);
    if (state == kCheckDone) async_->state.store(kCheckIdle, std::memory_order_release);
    discard_ = state == kCheckRequested;
  }
  unreachable_ = false;
}

std::optional<Vec7> BranchGuide::update(double t, const Vec7& q, const std::vector<Pose>& goals, const MotionObstacles& obstacles) {
  unreachable_ = false;
  if (!config_.enabled || goals.empty()) return std::nullopt;
  if (target_) {
    const double left = (q - *target_).cwiseAbs().maxCoeff();
    if (left < config_.arrive_rad) {
      target_.reset();
      reference_error_ = 0;
    } else if (left < best_left_ - config_.progress_rad) {
      best_left_ = left;
      progress_at_ = t;
    } else if (t - progress_at_ > config_.detour_stall_s) {
      // The MPC does not get there (the way is blocked): these goals are given up.
      target_.reset();
      reference_error_ = 0;  // the stall watch starts over from here
      unreachable_ = true;
      checked_at_ = t;
      return std::nullopt;
    }
  }
  if (!target_) to_waypoint_ = false;
  if (to_waypoint_) return target_;
  // A stall waits for the next check that can take it (in the guide's thread, one may be in flight).
  if (!target_ && stalled(t, q, goals)) pending_stall_ = true;
  if (async_) {  // the real robot's loop: the check runs in the guide's thread, its outcome applied when ready
    if (async_->state.load(std::memory_order_acquire) == kCheckDone) {
      if (!discard_) apply(async_->decision, t, q);
      discard_ = false;
      async_->state.store(kCheckIdle, std::memory_order_release);
      return target_;
    }
    if ((!pending_stall_ && t - checked_at_ < config_.check_period_s) || async_->state.load(std::memory_order_acquire) != kCheckIdle)
      return target_;
    checked_at_ = t;
    async_->stalled = pending_stall_;
    pending_stall_ = false;
    async_->q = q;
    async_->goals.assign(goals.begin(), goals.end());  // within the reserved room
    async_->obstacles = obstacles;
    async_->from = target_;
    async_->state.store(kCheckRequested, std::memory_order_release);
    return target_;
  }
  if (!pending_stall_ && t - checked_at_ < config_.check_period_s) return target_;
  checked_at_ = t;
  const bool stall = pending_stall_;
  pending_stall_ = false;
  apply(decide(q, goals, obstacles, target_, stall), t, q);
  return target_;
}

bool BranchGuide::stalled(double t, const Vec7& q, const std::vector<Pose>& goals) {
  const Pose T = chain_.tipPose(q);
  double error = std::numeric_limits<double>::infinity();
  for (const Pose& g : goals) {
    const double d = (T.translation() - g.translation()).norm() / config_.position_tolerance;
    const double a = Eigen::AngleAxisd(T.linear().transpose() * g.linear()).angle() * 180 / M_PI / config_.angle_tolerance_deg;
    error = std::min(error, std::max(d, a));
  }
  // Progress, or the goals moved away (a turning object, a moving hand): the watch starts over from here.
  const double p = config_.stall_progress;
  if (error <= 1 || reference_error_ == 0 || error < (1 - p) * reference_error_ || error > (1 + p) * reference_error_) {
    reference_error_ = error <= 1 ? 0 : error;
    reference_at_ = t;
    return false;
  }
  if (t - reference_at_ < config_.stall_s) return false;
  ++stalls_;
  reference_error_ = 0;
  return true;
}

void BranchGuide::apply(const Decision& d, double t, const Vec7& q) {
  if (d.reachable) {
    if (target_ && d.had_target) target_ = d.q_standoff;  // heading somewhere that still reaches a goal
    return;
  }
  if (d.best) {
    ++detours_;
    reference_error_ = 0;
    pending_stall_ = false;
    best_left_ = (q - *d.best).cwiseAbs().maxCoeff();
    progress_at_ = t;
  }
  unreachable_ = !d.best;
  target_ = d.best;
  to_waypoint_ = d.best && waypoint_ && *d.best == *waypoint_;
}

BranchGuide::Decision BranchGuide::decide(const Vec7& q, const std::vector<Pose>& goals, const MotionObstacles& obstacles,
                                          const std::optional<Vec7>& target, bool stalled) const {
  const EnvironmentDistance table = [&](const Eigen::Vector3d& p) {
    return obstacles.table ? signedDistance(*obstacles.table, p) : std::numeric_limits<double>::infinity();
  };
  // The table and the joint limits are walls. The hand (sphere and capsules, a coarse model) and the
  // camera's view of it (the MPC's occlusion capsule) are costs the MPC weighs: they only rank the
  // configurations a detour may head for. (Measured: with the hand sphere as a wall, the guide gave up
  // on a cracker box held by its bottom that the MPC without it grasped.)
  const EnvironmentDistance& environment = table;
  auto penalty = [&](const Vec7& qq) {
    int n = 0;
    if (obstacles.hand)
      n += !feasibility_.collision(qq, [&](const Eigen::Vector3d& p) { return signedDistance(*obstacles.hand, p); }).empty();
    if (obstacles.hand && obstacles.camera && occlusion_radius_ > 0)
      n += !feasibility_.collision(qq, [&](const Eigen::Vector3d& p) {
                              return geometry::capsuleDistance(*obstacles.camera, obstacles.hand->centre, occlusion_radius_, p);
                            }).empty();
    return n;
  };
  auto grasp = [&](const Pose& standoff) {  // the goals are standoffs: the grasp is line_in_m ahead
    Pose G = standoff;
    G.translation() += line_in_m_ * standoff.linear().col(2);
    return G;
  };
  Decision d;
  d.had_target = target.has_value();
  // Heading somewhere: keep going while that configuration still reaches a goal (the goals move with
  // the hand; IK from it follows them). Stalled: IK's way from here is not one the MPC takes.
  const Vec7 from = target ? *target : q;
  for (const Pose& goal : goals) {
    if (stalled) break;
    const GraspReach r = feasibility_.check(grasp(goal), line_in_m_, environment, table, from, false);
    if (r.feasible) {
      d.reachable = true;
      d.q_standoff = r.q_standoff;
      return d;
    }
  }
  // No goal from here: the nearest clear configuration at any goal, those clear of the hand and
  // out of the camera's view first, and of those the nearest whose joint line from here is as clear.
  struct Candidate {
    Vec7 q;
    int penalty;
    double distance;
  };
  std::vector<Candidate> candidates;
  for (const Pose& goal : goals)
    for (const Vec7& s : feasibility_.clearStandoffs(grasp(goal), line_in_m_, environment, table, q))
      candidates.push_back({s, penalty(s), (s - q).norm()});
  if (candidates.empty()) return d;
  // Stable: among equals the first found, whatever the standard library (as before the sort).
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.penalty != b.penalty ? a.penalty < b.penalty : a.distance < b.distance;
  });
  // The line's worst sample (its end excluded: the candidate's own penalty).
  auto linePenalty = [&](const Vec7& a, const Vec7& b) {
    int worst = 0;
    for (int i = 1; i < kLineSamples; ++i) worst = std::max(worst, penalty(a + (b - a) * (double(i) / kLineSamples)));
    return worst;
  };
  d.best = candidates.front().q;
  if (!config_.line_check) return d;
  const int lines = std::min<int>(candidates.size(), kLinesTried);
  for (int i = 0; i < lines; ++i)
    if (linePenalty(q, candidates[i].q) <= candidates[i].penalty) {
      d.best = candidates[i].q;
      return d;
    }
  // Every line tried crosses the hand or the view: by the waypoint, if the way there is clear.
  if (waypoint_ && penalty(*waypoint_) == 0 && linePenalty(q, *waypoint_) == 0 && (q - *waypoint_).cwiseAbs().maxCoeff() > config_.arrive_rad)
    d.best = *waypoint_;
  return d;
}

void BranchGuide::runAsync() {
  while (!async_->stop.load()) {
    if (async_->state.load(std::memory_order_acquire) != kCheckRequested) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    async_->decision = decide(async_->q, async_->goals, async_->obstacles, async_->from, async_->stalled);
    async_->state.store(kCheckDone, std::memory_order_release);
  }
}

void BranchGuide::setAsync() {
  if (async_) return;
  async_ = std::make_unique<Async>();
  async_->goals.reserve(PreparedGoals<float>::kMaxGoals);
  async_->thread = std::thread([this] { runAsync(); });
}

BranchGuide::~BranchGuide() {
  if (!async_) return;
  async_->stop.store(true);
  async_->thread.join();
}

}  // namespace handover
