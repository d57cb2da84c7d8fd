#include "controller/mpc/rollout_kinematics.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace handover {
namespace {

// URDF rpy of +-pi/2 leaves ~1e-17 where the rotation has zeros: classify with a tolerance.
bool near(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).cwiseAbs().maxCoeff() < 1e-12; }

// Splits `spheres` (indices) at the median along the axis where their centres spread most, until each
// part holds at most `max` spheres; appends the parts to `out`.
void splitGroups(const CollisionModel& m, std::vector<int> spheres, int max, std::vector<std::vector<int>>& out) {
  if (static_cast<int>(spheres.size()) <= max) {
    out.push_back(spheres);
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (int s : spheres) {
    lo = lo.cwiseMin(m.spheres[s].head<3>());
    hi = hi.cwiseMax(m.spheres[s].head<3>());
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  std::stable_sort(spheres.begin(), spheres.end(), [&](int a, int b) { return m.spheres[a][axis] < m.spheres[b][axis]; });
  const auto mid = spheres.begin() + spheres.size() / 2;
  splitGroups(m, std::vector<int>(spheres.begin(), mid), max, out);
  splitGroups(m, std::vector<int>(mid, spheres.end()), max, out);
}


// The Panda's structure (panda.urdf with the collision links of collision_spheres.yaml), as constants.
struct PandaFrame {
  bool px, py, pz;
  int rotation, joint, link;  // rotation: 0 identity, 1 +90 x, 2 -90 x, 3 general
};
constexpr PandaFrame kPanda[] = {
    {false, false, false, 0, -1, -1},  // link0
    {false, false, true, 0, 0, 0},     // link1
    {false, false, false, 2, 1, 1},    // link2
    {false, true, false, 1, 2, 2},     // link3
    {true, false, false, 1, 3, 3},     // link4
    {true, true, false, 2, 4, 4},      // link5
    {false, false, false, 1, 5, 5},    // link6
    {true, false, false, 1, 6, 6},     // link7
    {false, false, true, 0, -1, -1},   // link8
    {false, false, false, 3, -1, 7},   // hand
    {false, false, true, 0, -1, -1},   // tcp
};
constexpr size_t kPandaFrames = sizeof(kPanda) / sizeof(kPanda[0]);

}  // namespace

RolloutKinematics::RolloutKinematics(const KinematicChain& chain, const CollisionModel& collision)
    : collision_(collision) {
  for (size_t s = 0; s < collision.spheres.size(); ++s) radii_d_[s] = collision.spheres[s][3];
  for (size_t l = 0; l < collision.links.size(); ++l) radii_d_[CollisionModel::kMaxSpheres + l] = collision.links[l].bound_radius;
  for (size_t i = 0; i < std::size(radii_d_); ++i) radii_f_[i] = static_cast<float>(radii_d_[i]);
  for (size_t l = 0; l < collision.links.size(); ++l) {
    const CollisionModel::Link& link = collision.links[l];
    std::vector<int> all;
    for (int i = link.first; i < link.first + link.count; ++i) all.push_back(i);
    std::vector<std::vector<int>> parts;
    splitGroups(collision, all, kGroupSize, parts);
    group_base_.push_back(static_cast<int>(group_data_d_.size() / 4));
    groups_.emplace_back();
    for (const std::vector<int>& part : parts) {
      groups_.back().push_back({static_cast<int>(group_spheres_.size()), static_cast<int>(part.size())});
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int i : part) c += collision.spheres[i].head<3>();
      c /= static_cast<double>(part.size());
      double r = 0;
      for (int i : part) r = std::max(r, (collision.spheres[i].head<3>() - c).norm() + collision.spheres[i][3]);
      r *= 1 + 1e-6;  // float rounding of the centre must not make the bound miss a sphere
      for (int i : part) group_spheres_.push_back(i);
      for (double v : {c[0], c[1], c[2], r}) {
        group_data_d_.push_back(v);
        group_data_f_.push_back(static_cast<float>(v));
      }
    }
  }
  const Eigen::Matrix3d x_plus = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int i = 0; i < chain.numFrames(); ++i) {
    const KinematicChain::Frame& f = chain.frame(i);
    if (f.joint >= 0 && (f.axis - Eigen::Vector3d::UnitZ()).norm() > 1e-12)
      throw std::invalid_argument("RolloutKinematics: joint of frame '" + f.name + "' does not turn about local z");
    Frame<double> d{};
    d.rotation = near(f.R_parent, Eigen::Matrix3d::Identity()) ? Rotation::kIdentity
                 : near(f.R_parent, x_plus)                    ? Rotation::kXPlus90
                 : near(f.R_parent, x_plus.transpose())        ? Rotation::kXMinus90
                                                               : Rotation::kGeneral;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) d.R[r][c] = f.R_parent(r, c);
      d.p[r] = f.p_parent[r];
      d.p_nonzero[r] = f.p_parent[r] != 0;
    }
    d.joint = f.joint;
    d.collision_link = -1;
    for (size_t l = 0; l < collision.links.size(); ++l)
      if (collision.links[l].frame == i) d.collision_link = static_cast<int>(l);
    if (d.collision_link >= 0)
      for (int r = 0; r < 3; ++r) d.bound_centre[r] = collision.links[d.collision_link].bound_centre[r];
    frames_d_.push_back(d);
    Frame<float> fl{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) fl.R[r][c] = static_cast<float>(d.R[r][c]);
      fl.p[r] = static_cast<float>(d.p[r]);
      fl.p_nonzero[r] = d.p_nonzero[r];
    }
    fl.rotation = d.rotation;
    fl.joint = d.joint;
    fl.collision_link = d.collision_link;
    for (int r = 0; r < 3; ++r) fl.bound_centre[r] = static_cast<float>(d.bound_centre[r]);
    frames_f_.push_back(fl);
  }
  panda_ = frames_d_.size() == kPandaFrames;
  for (size_t i = 0; panda_ && i < kPandaFrames; ++i) {
    const Frame<double>& d = frames_d_[i];
    const PandaFrame& K = kPanda[i];
    panda_ = d.p_nonzero[0] == K.px && d.p_nonzero[1] == K.py && d.p_nonzero[2] == K.pz &&
             static_cast<int>(d.rotation) == K.rotation && d.joint == K.joint && d.collision_link == K.link;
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

// One frame of the chain: translation, fixed rotation, joint rotation, collision link. The structure
// (which translation components, which rotation, joint, link) comes from `Kind`: the frame's own fields
// in the generic loop, compile-time constants in the unrolled Panda path; the arithmetic is the same.
namespace {

template <typename V, typename S, typename F, typename Kind>
inline void frameStep(const F& f, const Kind& kind, const V* sn, const V* cs, V (&R)[3][3], V (&p)[3], V (&axis)[kDof][3],
                      V (&origin)[kDof][3], StepKinematics<V>& k) {
  for (int a = 0; a < 3; ++a)
    if (kind.p_nonzero(a))
      for (int r = 0; r < 3; ++r) p[r] = p[r] + R[r][a] * f.p[a];
  switch (kind.rotation()) {
    case 0:  // identity
      break;
    case 1:  // +90 degrees about x: columns (x, z, -y)
      for (int r = 0; r < 3; ++r) {
        const V y = R[r][1];
        R[r][1] = R[r][2];
        R[r][2] = -y;
      }
      break;
    case 2:  // -90 degrees about x: columns (x, -z, y)
      for (int r = 0; r < 3; ++r) {
        const V y = R[r][1];
        R[r][1] = -R[r][2];
        R[r][2] = y;
      }
      break;
    default:
      for (int r = 0; r < 3; ++r) {
        const V x = R[r][0], y = R[r][1], z = R[r][2];
        for (int c = 0; c < 3; ++c) R[r][c] = x * f.R[0][c] + y * f.R[1][c] + z * f.R[2][c];
      }
      break;
  }
  const int joint = kind.joint();
  if (joint >= 0) {
    for (int r = 0; r < 3; ++r) {
      axis[joint][r] = R[r][2];
      origin[joint][r] = p[r];
    }
    const V s = sn[joint], c = cs[joint];
    for (int r = 0; r < 3; ++r) {
      const V x = R[r][0], y = R[r][1];
      R[r][0] = c * x + s * y;
      R[r][1] = c * y - s * x;
    }
  }
  const int l = kind.link();
  if (l >= 0) {
    const S bx = f.bound_centre[0], by = f.bound_centre[1], bz = f.bound_centre[2];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) k.link_R[l][r][c] = R[r][c];
      k.link_p[l][r] = p[r];
      k.bound[l][r] = p[r] + R[r][0] * bx + R[r][1] * by + R[r][2] * bz;
    }
  }
}

// The frame's structure read from the frame (generic loop).
template <typename F>
struct RuntimeKind {
  const F& f;
  bool p_nonzero(int a) const { return f.p_nonzero[a]; }
  int rotation() const { return static_cast<int>(f.rotation); }
  int joint() const { return f.joint; }
  int link() const { return f.collision_link; }
};


template <size_t I>
struct FixedKind {
  static constexpr PandaFrame K = kPanda[I];
  constexpr bool p_nonzero(int a) const { return a == 0 ? K.px : a == 1 ? K.py : K.pz; }
  constexpr int rotation() const { return K.rotation; }
  constexpr int joint() const { return K.joint; }
  constexpr int link() const { return K.link; }
};

}  // namespace

template <typename V>
void RolloutKinematics::compute(StepKinematics<V>& k) const {
  if (panda_) computePanda(k, std::make_index_sequence<kPandaFrames>());
  else computeGeneric(k);
}

// Joint axes and origins to the TCP Jacobian, the TCP pose.
template <typename V>
inline void finish(StepKinematics<V>& k, const V (&R)[3][3], const V (&p)[3], const V (&axis)[kDof][3], const V (&origin)[kDof][3]) {
  k.spheres_ready = 0;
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

template <typename V>
void RolloutKinematics::computeGeneric(StepKinematics<V>& k) const {
  using S = typename Scalar<V>::type;
  V sn[kDof], cs[kDof];  // all joints first: independent polynomials overlap in the pipeline
  for (int j = 0; j < kDof; ++j) simd::sincos(k.q[j], sn[j], cs[j]);
  V R[3][3] = {{V{} + S(1), V{}, V{}}, {V{}, V{} + S(1), V{}}, {V{}, V{}, V{} + S(1)}};
  V p[3] = {V{}, V{}, V{}};
  V axis[kDof][3], origin[kDof][3];
  for (const Frame<S>& f : frames<S>()) frameStep<V, S>(f, RuntimeKind<Frame<S>>{f}, sn, cs, R, p, axis, origin, k);
  finish(k, R, p, axis, origin);
}

// The same, unrolled over the Panda's frames with their structure as constants: no branches, and the
// compiler schedules across frames.
template <typename V, size_t... I>
void RolloutKinematics::computePanda(StepKinematics<V>& k, std::index_sequence<I...>) const {
  using S = typename Scalar<V>::type;
  V sn[kDof], cs[kDof];
  for (int j = 0; j < kDof; ++j) simd::sincos(k.q[j], sn[j], cs[j]);
  V R[3][3] = {{V{} + S(1), V{}, V{}}, {V{}, V{} + S(1), V{}}, {V{}, V{}, V{} + S(1)}};
  V p[3] = {V{}, V{}, V{}};
  V axis[kDof][3], origin[kDof][3];
  const Frame<S>* f = frames<S>().data();
  (frameStep<V, S>(f[I], FixedKind<I>{}, sn, cs, R, p, axis, origin, k), ...);
  finish(k, R, p, axis, origin);
}

template <typename V>
void RolloutKinematics::computeSpheres(const StepKinematics<V>& k, int l) const {
  using S = typename Scalar<V>::type;
  const CollisionModel::Link& link = collision_.links[l];
  const V(&R)[3][3] = k.link_R[l];
  const V* p = k.link_p[l];
  for (int s = link.first; s < link.first + link.count; ++s) {
    const Eigen::Vector4d& local = collision_.spheres[s];
    const S x = S(local[0]), y = S(local[1]), z = S(local[2]);
    for (int r = 0; r < 3; ++r) k.sphere[s][r] = p[r] + R[r][0] * x + R[r][1] * y + R[r][2] * z;
  }
  k.spheres_ready |= 1u << l;
}

template void RolloutKinematics::compute<simd::vf>(StepKinematics<simd::vf>&) const;
template void RolloutKinematics::compute<double>(StepKinematics<double>&) const;
template void RolloutKinematics::computeSpheres<simd::vf>(const StepKinematics<simd::vf>&, int) const;
template void RolloutKinematics::computeSpheres<double>(const StepKinematics<double>&, int) const;

}  // namespace handover
