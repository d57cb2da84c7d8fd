#include "controller/task/grasp_feasibility.h"

#include <cmath>
#include <cstdint>
#include <random>

#include "controller/robot/panda_constants.h"
#include "perception/grasp.h"

namespace handover {

void fields(ConfigFields& f, FeasibilityConfig& c) {
  f.field("random_seeds", c.random_seeds, 0, 10000);
  f.field("seed", c.seed, UINT64_MAX);
  f.field("line_step", c.line_step, 1e-3, 0.1);
  f.field("clearance", c.clearance, -0.1, 0.1);
  f.field("limit_margin", c.limit_margin, 0, 0.5);
  f.field("position_tolerance", c.position_tolerance, 1e-6, 0.1);
  f.field("angle_tolerance_deg", c.angle_tolerance_deg, 1e-3, 30);
}

GraspFeasibility::GraspFeasibility(const KinematicChain& chain, const CollisionModel& collision,
                                   const FeasibilityConfig& config)
    : chain_(chain), collision_(collision), config_(config) {
  ik_.limit_margin = config.limit_margin;
  ik_.position_tolerance = config.position_tolerance;
  ik_.angle_tolerance = config.angle_tolerance_deg * M_PI / 180;
  seeds_.push_back(pandaHome());
  const JointLimits& L = chain.limits();
  std::mt19937_64 rng(config.seed);
  for (int s = 0; s < config.random_seeds; ++s) {
    Vec7 q;
    for (int j = 0; j < kDof; ++j)
      q[j] = std::uniform_real_distribution<double>(L.q_min[j] + config.limit_margin, L.q_max[j] - config.limit_margin)(rng);
    seeds_.push_back(q);
  }
}

std::string GraspFeasibility::collision(const Vec7& q, const EnvironmentDistance& environment) const {
  std::vector<Pose> frames;
  std::vector<Eigen::Vector4d> spheres;
  chain_.forward(q, frames);
  collision_.place(frames, spheres);
  for (const CollisionModel::Link& link : collision_.links)
    for (int i = link.first; i < link.first + link.count; ++i)
      if (environment(spheres[i].head<3>()) - spheres[i][3] < config_.clearance) return link.name + " hits the surroundings";
  for (const auto& [a, b] : collision_.self_pairs) {
    const CollisionModel::Link& la = collision_.links[a];
    const CollisionModel::Link& lb = collision_.links[b];
    for (int i = la.first; i < la.first + la.count; ++i)
      for (int j = lb.first; j < lb.first + lb.count; ++j)
        if ((spheres[i].head<3>() - spheres[j].head<3>()).norm() < spheres[i][3] + spheres[j][3])
          return "self collision (" + la.name + ", " + lb.name + ")";
  }
  return {};
}

std::vector<Vec7> GraspFeasibility::starts(const Vec7& q_start, bool search) const {
  std::vector<Vec7> out{q_start};
  if (search)
    for (const Vec7& s : seeds_)
      if (s != q_start) out.push_back(s);  // home is a seed, and often the start too
  return out;
}

// From one IK start: the standoff, then the line in. True with out.q_standoff and out.q_grasp set when clear;
// otherwise out.blocked says where.
bool GraspFeasibility::fromStart(const Vec7& seed, const Pose& T_grasp, double standoff_m,
                                 const EnvironmentDistance& environment, const EnvironmentDistance& line_environment,
                                 GraspReach& out) const {
  const Pose T_standoff = standoffPose(T_grasp, standoff_m);
  const int steps = standoff_m > 0 ? std::max(1, static_cast<int>(std::ceil(standoff_m / config_.line_step))) : 0;
  // Along the line each configuration starts from the previous one; a jump means IK changed branch.
  constexpr double kMaxJump = 0.35;  // rad per step, any joint
  const IkResult standoff = solveIk(chain_, T_standoff, seed, ik_);
  if (!standoff.converged) return false;
  ++out.ik_solutions;
  if (std::string hit = collision(standoff.q, environment); !hit.empty()) {
    out.blocked = "at the standoff: " + hit;
    return false;
  }
  Vec7 q = standoff.q;
  for (int s = 1; s <= steps; ++s) {
    Pose T = T_standoff;
    T.translation() += (T_grasp.translation() - T_standoff.translation()) * (static_cast<double>(s) / steps);
    const IkResult r = solveIk(chain_, T, q, ik_);
    if (!r.converged || (r.q - q).cwiseAbs().maxCoeff() > kMaxJump) {
      out.blocked = "on the line in: no IK solution near the last";
      return false;
    }
    if (std::string hit = collision(r.q, line_environment); !hit.empty()) {
      out.blocked = "on the line in: " + hit;
      return false;
    }
    q = r.q;
  }
  out.q_standoff = standoff.q;
  out.q_grasp = q;
  return true;
}

GraspReach GraspFeasibility::check(const Pose& T_grasp, double standoff_m, const EnvironmentDistance& environment,
                                   const EnvironmentDistance& line_environment, const Vec7& q_start, bool search) const {
  GraspReach out;
  out.blocked = "no IK solution";
  for (const Vec7& seed : starts(q_start, search))
    if (fromStart(seed, T_grasp, standoff_m, environment, line_environment, out)) {
      out.feasible = true;
      out.blocked.clear();
      return out;
    }
  return out;
}

std::vector<Vec7> GraspFeasibility::clearStandoffs(const Pose& T_grasp, double standoff_m,
                                                   const EnvironmentDistance& environment,
                                                   const EnvironmentDistance& line_environment,
                                                   const Vec7& q_start) const {
  std::vector<Vec7> out;
  GraspReach scratch;
  for (const Vec7& seed : starts(q_start, true))
    if (fromStart(seed, T_grasp, standoff_m, environment, line_environment, scratch)) out.push_back(scratch.q_standoff);
  return out;
}

}  // namespace handover
