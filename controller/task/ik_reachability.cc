#include "controller/task/ik_reachability.h"

#include <cmath>
#include <limits>

#include "controller/robot/panda_constants.h"

namespace handover {

Vec7 jointLimitWeights(const JointLimits& L, const Vec7& q) {
  Vec7 w;
  for (int i = 0; i < kDof; ++i) {
    const double lo = L.q_min[i], hi = L.q_max[i], t = std::clamp(q[i], lo + 1e-9, hi - 1e-9);
    const double p = (hi - lo) * (hi - lo) * (2 * t - hi - lo) / (4 * (hi - t) * (hi - t) * (t - lo) * (t - lo));
    w[i] = 1 / std::sqrt(1 + std::abs(p));
  }
  return w;
}

double weightedManipulability(const KinematicChain& chain, const Vec7& q) {
  Pose T;
  Mat6x7 J;
  chain.tipPoseJacobian(q, T, J);
  const Eigen::Matrix<double, 6, 6> JWJt = J * jointLimitWeights(chain.limits(), q).asDiagonal() * J.transpose();
  return std::sqrt(std::max(0.0, JWJt.determinant()));
}

IkReachability::IkReachability(const KinematicChain& chain, std::vector<Vec7> seeds, IkOptions options)
    : chain_(chain), seeds_(std::move(seeds)), options_(options) {}

double IkReachability::score(const Pose& T) const {
  double best = -std::numeric_limits<double>::infinity();
  double closest = std::numeric_limits<double>::infinity();
  std::vector<Vec7> seeds = seeds_;
  // One more seed with the base joint already turned toward the target.
  Vec7 toward = pandaHome();
  toward[0] = std::atan2(T.translation().y(), T.translation().x());
  seeds.push_back(toward);
  for (const Vec7& seed : seeds) {
    const IkResult r = solveIk(chain_, T, seed, options_);
    if (r.converged) {
      best = std::max(best, weightedManipulability(chain_, r.q));
    } else {
      closest = std::min(closest, r.position_error + options_.rotation_weight * r.angle_error);
    }
  }
  return std::isfinite(best) ? best : -closest;
}

std::vector<Vec7> defaultIkSeeds() {
  std::vector<Vec7> seeds;
  for (double q7 : {0.0, 1.5707963267948966, -1.5707963267948966}) {
    Vec7 q = pandaHome();
    q[6] += q7;
    seeds.push_back(q);
  }
  return seeds;
}

}  // namespace handover
