#include "perception/vision/rigid_icp.h"

#include <Eigen/SVD>
#include <algorithm>

#include "perception/vision/voxel_index.h"

namespace handover {

Pose kabsch(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  Pose T = Pose::Identity();
  if (a.empty() || a.size() != b.size()) return T;
  Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= a.size();
  mb /= b.size();
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) H += (a[i] - ma) * (b[i] - mb).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  T.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  T.translation() = mb - T.linear() * ma;
  return T;
}

namespace {

constexpr size_t kMaxSourcePoints = 300;

// One linearised point-to-plane step: the small motion (rotation vector w, translation t) minimising
// sum ((p + w x p + t - q) . n)^2.
Pose pointToPlaneStep(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& q,
                      const std::vector<Eigen::Vector3d>& n) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    Eigen::Matrix<double, 6, 1> J;
    J << p[i].cross(n[i]), n[i];
    A += J * J.transpose();
    b -= J * (p[i] - q[i]).dot(n[i]);
  }
  // A little damping: a plane alone leaves sliding directions undetermined.
  A += 1e-9 * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 6, 1> x = A.ldlt().solve(b);
  Pose T = Pose::Identity();
  const Eigen::Vector3d w = x.head<3>();
  if (w.norm() > 0) T.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  T.translation() = x.tail<3>();
  return T;
}

}  // namespace

IcpResult alignRigid(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                     const Pose& initial, double max_distance, int iterations, const std::vector<Eigen::Vector3d>* target_normals) {
  IcpResult r;
  r.motion = initial;
  if (source.size() < 3 || target.size() < 3) return r;
  const bool planes = target_normals && target_normals->size() == target.size();
  VoxelIndex index(max_distance);
  index.build(target);
  std::vector<Eigen::Vector3d> a, b, n;
  for (int it = 0; it < iterations; ++it) {
    a.clear();
    b.clear();
    n.clear();
    double sum2 = 0;
    // Every stride-th source point: a few hundred pin a rigid motion down.
    const size_t stride = std::max<size_t>(1, source.size() / kMaxSourcePoints);
    for (size_t si = 0; si < source.size(); si += stride) {
      const Eigen::Vector3d p = r.motion * source[si];
      double d = 0;
      const int j = index.nearest(p, max_distance, &d);
      if (j < 0 || (planes && (*target_normals)[j].isZero())) continue;
      a.push_back(p);
      b.push_back(target[j]);
      if (planes) n.push_back((*target_normals)[j]);
      sum2 += d * d;
    }
    r.matched = static_cast<int>(a.size());
    if (r.matched < (planes ? 6 : 3)) return r;
    r.rms = std::sqrt(sum2 / r.matched);
    const Pose step = planes ? pointToPlaneStep(a, b, n) : kabsch(a, b);
    r.motion = step * r.motion;
    if (step.translation().norm() < 1e-5 && Eigen::AngleAxisd(step.linear()).angle() < 1e-5) {
      r.converged = true;
      break;
    }
  }
  return r;
}

}  // namespace handover
