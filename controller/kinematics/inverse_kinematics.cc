#include "controller/kinematics/inverse_kinematics.h"

#include "controller/kinematics/resolved_rate.h"

namespace handover {

IkResult solveIk(const KinematicChain& chain, const Pose& T_target, const Vec7& q_seed, const IkOptions& o) {
  const JointLimits& limits = chain.limits();
  const Vec7 lo = limits.q_min.array() + o.limit_margin, hi = limits.q_max.array() - o.limit_margin;
  IkResult r;
  r.q = q_seed.cwiseMax(lo).cwiseMin(hi);
  Pose T;
  Mat6x7 J;
  for (r.iterations = 0; r.iterations <= o.max_iterations; ++r.iterations) {
    chain.tipPoseJacobian(r.q, T, J);
    Vec6 e;
    e.head<3>() = T_target.translation() - T.translation();
    const Eigen::AngleAxisd dR(T_target.linear() * T.linear().transpose());
    e.tail<3>() = dR.angle() * dR.axis();
    r.position_error = e.head<3>().norm();
    r.angle_error = dR.angle();
    if (r.position_error < o.position_tolerance && r.angle_error < o.angle_tolerance) {
      r.converged = true;
      break;
    }
    if (r.iterations == o.max_iterations) break;
    // Weight rotation into metres so both errors shrink together.
    e.tail<3>() *= o.rotation_weight;
    J.bottomRows<3>() *= o.rotation_weight;
    Vec7 dq = dampedLeastSquares(J, e, o.damping);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > o.max_step) dq *= o.max_step / largest;
    r.q = (r.q + dq).cwiseMax(lo).cwiseMin(hi);
  }
  return r;
}

}  // namespace handover
