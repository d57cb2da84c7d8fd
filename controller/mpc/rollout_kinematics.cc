#include "controller/mpc/rollout_kinematics.h"

#include <stdexcept>

namespace handover {

RolloutKinematics::RolloutKinematics(const KinematicChain& chain, const CollisionModel& collision)
    : collision_(collision) {
  for (int i = 0; i < chain.numFrames(); ++i) {
    const KinematicChain::Frame& f = chain.frame(i);
    if (f.joint >= 0 && (f.axis - Eigen::Vector3d::UnitZ()).norm() > 1e-12)
      throw std::invalid_argument("RolloutKinematics: joint of frame '" + f.name + "' does not turn about local z");
    Frame<double> d{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) d.R[r][c] = f.R_parent(r, c);
      d.p[r] = f.p_parent[r];
    }
    d.identity_R = f.R_parent.isIdentity(1e-15);
    d.joint = f.joint;
    d.collision_link = -1;
    for (size_t l = 0; l < collision.links.size(); ++l)
      if (collision.links[l].frame == i) d.collision_link = static_cast<int>(l);
    frames_d_.push_back(d);
    Frame<float> fl{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) fl.R[r][c] = static_cast<float>(d.R[r][c]);
      fl.p[r] = static_cast<float>(d.p[r]);
    }
    fl.identity_R = d.identity_R;
    fl.joint = d.joint;
    fl.collision_link = d.collision_link;
    frames_f_.push_back(fl);
  }
}

template <>
const std::vector<RolloutKinematics::Frame<float>>& RolloutKinematics::frames<float>() const {
  return frames_f_;
}
template <>
const std::vector<RolloutKinematics::Frame<double>>& RolloutKinematics::frames<double>() const {
  return frames_d_;
}

template <typename V>
void RolloutKinematics::compute(StepKinematics<V>& k) const {
  using S = typename Scalar<V>::type;
  using simd::sincos;
  V R[3][3] = {{V{} + S(1), V{}, V{}}, {V{}, V{} + S(1), V{}}, {V{}, V{}, V{} + S(1)}};
  V p[3] = {V{}, V{}, V{}};
  V axis[kDof][3], origin[kDof][3];
  const auto& frames = this->frames<S>();
  for (size_t i = 0; i < frames.size(); ++i) {
    const Frame<S>& f = frames[i];
    for (int r = 0; r < 3; ++r) p[r] = p[r] + R[r][0] * f.p[0] + R[r][1] * f.p[1] + R[r][2] * f.p[2];
    if (!f.identity_R) {
      V n[3][3];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          V acc = V{};
          for (int m = 0; m < 3; ++m)
            if (f.R[m][c] != S(0)) acc = acc + R[r][m] * f.R[m][c];
          n[r][c] = acc;
        }
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R[r][c] = n[r][c];
    }
    if (f.joint >= 0) {
      for (int r = 0; r < 3; ++r) {
        axis[f.joint][r] = R[r][2];
        origin[f.joint][r] = p[r];
      }
      V s, c;
      sincos(k.q[f.joint], s, c);
      for (int r = 0; r < 3; ++r) {
        const V x = R[r][0], y = R[r][1];
        R[r][0] = c * x + s * y;
        R[r][1] = c * y - s * x;
      }
    }
    if (f.collision_link >= 0) {
      const CollisionModel::Link& link = collision_.links[f.collision_link];
      for (int sph = link.first; sph < link.first + link.count; ++sph) {
        const Eigen::Vector4d& local = collision_.spheres[sph];
        const S lx = S(local[0]), ly = S(local[1]), lz = S(local[2]);
        for (int r = 0; r < 3; ++r) k.sphere[sph][r] = p[r] + R[r][0] * lx + R[r][1] * ly + R[r][2] * lz;
      }
      const S bx = S(link.bound_centre[0]), by = S(link.bound_centre[1]), bz = S(link.bound_centre[2]);
      for (int r = 0; r < 3; ++r) k.bound[f.collision_link][r] = p[r] + R[r][0] * bx + R[r][1] * by + R[r][2] * bz;
    }
  }
  for (int r = 0; r < 3; ++r) {
    k.tcp_p[r] = p[r];
    for (int c = 0; c < 3; ++c) k.tcp_R[r][c] = R[r][c];
  }
  for (int j = 0; j < kDof; ++j) {
    const V dx = p[0] - origin[j][0], dy = p[1] - origin[j][1], dz = p[2] - origin[j][2];
    const V* z = axis[j];
    k.J[0][j] = z[1] * dz - z[2] * dy;
    k.J[1][j] = z[2] * dx - z[0] * dz;
    k.J[2][j] = z[0] * dy - z[1] * dx;
    k.J[3][j] = z[0];
    k.J[4][j] = z[1];
    k.J[5][j] = z[2];
  }
}

template void RolloutKinematics::compute<simd::vf>(StepKinematics<simd::vf>&) const;
template void RolloutKinematics::compute<double>(StepKinematics<double>&) const;

}  // namespace handover
