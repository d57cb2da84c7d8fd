#include "perception/vision/cloud_grasp_sampler.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "controller/geometry/pose_distance.h"
#include "perception/vision/object_axes.h"

namespace handover {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Columns x, y (closing), z (approach).
Eigen::Matrix3d frameOf(const Eigen::Vector3d& approach, const Eigen::Vector3d& closing) {
  Eigen::Matrix3d R;
  R.col(2) = approach.normalized();
  R.col(1) = (closing - closing.dot(R.col(2)) * R.col(2)).normalized();
  R.col(0) = R.col(1).cross(R.col(2));
  return R;
}

std::vector<Eigen::Vector3d> inFrame(const Eigen::Matrix3d& R, const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> q(points.size());
  for (size_t i = 0; i < points.size(); ++i) q[i] = R.transpose() * points[i];
  return q;
}

}  // namespace

void fields(ConfigFields& f, CloudGraspConfig& c) {
  f.field("depth", c.depth, 0, 0.05);
  f.field("stroke_margin", c.stroke_margin, 0, 0.04);
  f.field("gap", c.gap, 0.002, 0.1);
  f.field("slab_step", c.slab_step, 0.002, 0.1);
  f.field("axis_separation_deg", c.axis_separation_deg, 0, 90);
  f.field("clearance", c.clearance, 0, 0.05);
  f.field("hand_clearance", c.hand_clearance, 0, 0.1);
  f.field("table_height", c.table_height, -2, 2);
  f.field("table_clearance", c.table_clearance, 0, 0.2);
  f.field("end_probe", c.end_probe, 0, 0.05);
  f.field("min_outward_approach", c.min_outward_approach, -1, 1);
  f.field("face_alignment", c.face_alignment, 0, 1);
  f.field("edge_alignment", c.edge_alignment, 0, 1);
  f.field("min_points", c.min_points, 1, 1000);
  f.field("max_grasps", c.max_grasps, 1, 10000);
}

CloudGraspSampler::CloudGraspSampler(const CloudGraspConfig& config, const GripperGeometry& gripper)
    : config_(config), gripper_(gripper), surface_(gripper.surfacePoints(gripper.max_width, 0.01)) {}

CloudGraspSampler::View CloudGraspSampler::view(const Eigen::Matrix3d& R, const GraspScene& scene, bool sorted) const {
  View v;
  v.R = R;
  v.sorted = sorted;
  v.scene = &scene;
  v.object = inFrame(R, scene.object);
  v.hand = inFrame(R, scene.hand);
  // Unsorted (one grasp to check), the indices stay in order and every point is scanned.
  auto byX = [sorted](const std::vector<Eigen::Vector3d>& q) {
    std::vector<int> order(q.size());
    std::iota(order.begin(), order.end(), 0);
    if (sorted) std::sort(order.begin(), order.end(), [&](int a, int b) { return q[a].x() < q[b].x(); });
    return order;
  };
  v.object_by_x = byX(v.object);
  v.hand_by_x = byX(v.hand);
  return v;
}

bool CloudGraspSampler::collides(const View& v, const Eigen::Vector3d& tcp) const {
  const GripperGeometry& g = gripper_;
  const Eigen::Vector3d left = tcp + g.fingerCentre(1, g.max_width), right = tcp + g.fingerCentre(-1, g.max_width);
  const Eigen::Vector3d hand = tcp + g.handCentre();
  // Only points within the gripper's breadth along x can touch it (sorted views: a range of them).
  auto any = [&](const std::vector<Eigen::Vector3d>& q, const std::vector<int>& by_x, double clearance) {
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(clearance);
    const Eigen::Vector3d finger_half = g.fingerHalfExtents() + pad, hand_half = g.hand_half_extents + pad;
    const double reach_x = std::max(finger_half.x(), hand_half.x());
    const bool sorted = v.sorted;
    auto lo = sorted ? std::lower_bound(by_x.begin(), by_x.end(), tcp.x() - reach_x, [&](int i, double x) { return q[i].x() < x; })
                     : by_x.begin();
    for (auto it = lo; it != by_x.end(); ++it) {
      const Eigen::Vector3d& p = q[*it];
      if (std::abs(p.x() - tcp.x()) > reach_x) {
        if (sorted && p.x() > tcp.x()) break;
        continue;
      }
      if (((p - left).cwiseAbs() - finger_half).maxCoeff() <= 0) return true;
      if (((p - right).cwiseAbs() - finger_half).maxCoeff() <= 0) return true;
      if (((p - hand).cwiseAbs() - hand_half).maxCoeff() <= 0) return true;
    }
    return false;
  };
  if (any(v.object, v.object_by_x, config_.clearance) || any(v.hand, v.hand_by_x, config_.hand_clearance)) return true;
  // Where the hand may be unseen: behind its visible surface.
  if (v.scene && v.scene->hidden_hand)
    for (const Eigen::Vector3d& p : surface_)
      if (v.scene->hidden_hand(v.R * (tcp + p))) return true;
  // The table: no corner of the fingers or the hand body below its clearance.
  const Eigen::Vector3d finger_half = g.fingerHalfExtents(), hand_half = g.hand_half_extents;
  for (const auto& [centre, half] : {std::pair{left, finger_half}, std::pair{right, finger_half}, std::pair{hand, hand_half}})
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner = centre + Eigen::Vector3d(k & 1 ? half.x() : -half.x(), k & 2 ? half.y() : -half.y(),
                                                              k & 4 ? half.z() : -half.z());
      if ((v.R * corner).z() < config_.table_height + config_.table_clearance) return true;
    }
  return false;
}

bool CloudGraspSampler::place(const View& v, const std::vector<int>& piece, CloudGrasp& out) const {
  const std::vector<Eigen::Vector3d>& normals = v.scene->normals;
  const GripperGeometry& g = gripper_;
  const CloudGraspConfig& c = config_;
  const Eigen::Matrix3d& R = v.R;
  double z_min = 1e9, z_max = -1e9;
  for (int i : piece) {
    z_min = std::min(z_min, v.object[i].z());
    z_max = std::max(z_max, v.object[i].z());
  }
  // The pads' middle goes `depth` past the first surface, or to the middle of a thinner piece.
  const double tcp_z = z_min + std::min(c.depth, (z_max - z_min) / 2) + g.padOffset();
  const double z_lo = tcp_z + g.finger_tip - g.finger_length, z_hi = tcp_z + g.finger_tip;
  const double pad_lo = tcp_z + g.finger_tip - g.pad_length;
  double y_lo = 1e9, y_hi = -1e9, x_sum = 0;
  int between = 0, under_pads = 0;
  for (int i : piece) {
    const Eigen::Vector3d& q = v.object[i];
    if (q.z() < z_lo || q.z() > z_hi) continue;
    y_lo = std::min(y_lo, q.y());
    y_hi = std::max(y_hi, q.y());
    x_sum += q.x();
    ++between;
    under_pads += q.z() >= pad_lo;
  }
  if (between < c.min_points) return false;
  const double width = y_hi - y_lo;
  if (width > g.max_width - 2 * c.stroke_margin) return false;
  // An end the robot's arm hides may not be the object's end (a box cut by the arm in front of it looks
  // narrow): just past each end, between the pads' depths, the camera must see past the robot.
  if (v.scene->hidden_by_robot) {
    const double x = (x_sum / between);
    for (double y : {y_lo - c.end_probe, y_hi + c.end_probe})
      for (double z : {pad_lo, 0.5 * (pad_lo + z_hi), z_hi})
        if (v.scene->hidden_by_robot(R * Eigen::Vector3d(x, y, z))) return false;
  }
  // Contacts: each end of the piece seen as a face under the pad (normals along the closing direction:
  // in the friction cone), or as the edge of faces turned away from it (a face the camera cannot see,
  // parallel to the pad, as on a box); a slanted face (a corner between the two) would let the object
  // slip, and at least one face must be seen.
  double side_sum[2] = {0, 0};
  int side_n[2] = {0, 0};
  for (int i : piece) {
    const Eigen::Vector3d& q = v.object[i];
    if (q.z() < z_lo || q.z() > z_hi) continue;
    const int side = q.y() - y_lo < 0.004 ? 0 : y_hi - q.y() < 0.004 ? 1 : -1;
    if (side < 0 || normals[i].isZero()) continue;
    side_sum[side] += std::abs(normals[i].dot(R.col(1)));
    ++side_n[side];
  }
  int faces = 0;
  for (int s = 0; s < 2; ++s) {
    const double alignment = side_n[s] ? side_sum[s] / side_n[s] : 0;
    if (alignment > c.edge_alignment && alignment < c.face_alignment) return false;
    faces += alignment >= c.face_alignment;
  }
  if (faces == 0) return false;
  const Eigen::Vector3d tcp(x_sum / between, (y_lo + y_hi) / 2, tcp_z);
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = R * tcp;
  // Not from behind the object: the approach must not point back toward the robot.
  const Eigen::Vector3d outward = Eigen::Vector3d(T.translation().x(), T.translation().y(), 0).normalized();
  if (R.col(2).dot(outward) < c.min_outward_approach) return false;
  if (collides(v, tcp)) return false;
  const double antipodal = 0.5 * faces;
  const double support = std::min(1.0, under_pads / 10.0);
  const double margin = 1 - width / g.max_width;
  out.T_base_grasp = T;
  out.width = width;
  out.score = 0.5 * antipodal + 0.3 * support + 0.2 * margin;
  return true;
}

std::vector<CloudGrasp> CloudGraspSampler::sample(const GraspScene& scene, int part, int parts) const {
  const std::vector<Eigen::Vector3d>& object = scene.object;
  const std::vector<Eigen::Vector3d>& normals = scene.normals;
  const CloudGraspConfig& c = config_;
  std::vector<CloudGrasp> found;
  if (object.size() < static_cast<size_t>(c.min_points)) return found;
  const Eigen::Vector3d centroid = std::accumulate(object.begin(), object.end(), Eigen::Vector3d(Eigen::Vector3d::Zero())) / object.size();
  Eigen::Vector3d outward(centroid.x(), centroid.y(), 0);
  outward = outward.norm() > 1e-6 ? outward.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  // The object's axes from its normals (a box's face normals; a cylinder's axis and two across it). The
  // points' own principal axes are skewed by what the camera does not see.
  const std::vector<Eigen::Vector3d> axes = objectAxes(normals);
  // Approaches: top-down, from the robot's side (straight and turned 45 degrees either way), and along
  // the object's axes into it from the robot's side or the top; not from below or behind. Diagonals
  // onto a box's edges are left out: the pads would close on the edge.
  const double separation = std::cos(c.axis_separation_deg * kPi / 180);
  std::vector<Eigen::Vector3d> approaches;
  const Eigen::Vector3d sight = scene.camera ? Eigen::Vector3d((centroid - *scene.camera).normalized()) : Eigen::Vector3d::Zero();
  auto addApproach = [&](Eigen::Vector3d a) {
    if (a.dot(outward + down) < 0) a = -a;
    if (a.z() > 0.3 || a.dot(outward) < c.min_outward_approach || a.dot(sight) < 0) return;
    if (std::none_of(approaches.begin(), approaches.end(), [&](const Eigen::Vector3d& k) { return k.dot(a) > separation; }))
      approaches.push_back(a);
  };
  // The object's axes first: a generic direction a few degrees off an axis would take its place and
  // close across the object askew (wider than it is).
  for (const Eigen::Vector3d& e : axes) addApproach(e);
  addApproach(down);
  addApproach(outward);
  for (double yaw : {kPi / 4, -kPi / 4}) addApproach(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * outward);
  std::vector<int> slab, piece;
  int orientation = 0;
  for (const Eigen::Vector3d& a : approaches) {
    // Closing directions: the axes across this approach, each once.
    std::vector<Eigen::Vector3d> closing;
    for (const Eigen::Vector3d& e : axes) {
      const Eigen::Vector3d b = e - e.dot(a) * a;
      if (b.norm() < 0.3) continue;  // nearly along the approach
      const Eigen::Vector3d bn = b.normalized();
      if (std::none_of(closing.begin(), closing.end(), [&](const Eigen::Vector3d& k) { return std::abs(k.dot(bn)) > separation; }))
        closing.push_back(bn);
    }
    for (const Eigen::Vector3d& b : closing) {
      if (orientation++ % parts != part % parts) continue;
      const View v = view(frameOf(a, b), scene);
      const std::vector<Eigen::Vector3d>& q = v.object;
      const double x_min = q[v.object_by_x.front()].x(), x_max = q[v.object_by_x.back()].x();
      size_t first = 0;
      for (double x0 = x_min + gripper_.finger_breadth / 2; x0 <= x_max + 1e-9; x0 += c.slab_step) {
        slab.clear();
        while (first < v.object_by_x.size() && q[v.object_by_x[first]].x() < x0 - gripper_.finger_breadth / 2) ++first;
        for (size_t s = first; s < v.object_by_x.size() && q[v.object_by_x[s]].x() <= x0 + gripper_.finger_breadth / 2; ++s)
          slab.push_back(v.object_by_x[s]);
        std::sort(slab.begin(), slab.end(), [&](int i, int j) { return q[i].y() != q[j].y() ? q[i].y() < q[j].y() : i < j; });
        for (size_t s = 0; s < slab.size();) {
          piece.clear();
          size_t e = s;
          while (e < slab.size() && (e == s || q[slab[e]].y() - q[slab[e - 1]].y() <= c.gap)) piece.push_back(slab[e++]);
          s = e;
          CloudGrasp grasp;
          if (place(v, piece, grasp)) found.push_back(grasp);
        }
      }
    }
  }
  // Best first (ties in generation order; indices sorted: std::stable_sort's buffer ignores Eigen's
  // alignment); near-duplicates (3 cm of pose distance, either flip) suppressed.
  std::vector<int> order(found.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return found[a].score != found[b].score ? found[a].score > found[b].score : a < b; });
  std::vector<CloudGrasp> kept;
  for (int i : order) {
    const CloudGrasp& g = found[i];
    if (static_cast<int>(kept.size()) >= c.max_grasps) break;
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const CloudGrasp& k) { return sameGrasp(g.T_base_grasp, k.T_base_grasp, 0.03); });
    if (!duplicate) kept.push_back(g);
  }
  return kept;
}

bool CloudGraspSampler::refine(const GraspScene& scene, CloudGrasp& grasp) const {
  const View v = view(grasp.T_base_grasp.linear(), scene, false);
  const Eigen::Vector3d centre = v.R.transpose() * grasp.T_base_grasp.translation();
  // The slab through the grasp, and the piece of it under the grasp's centre.
  std::vector<int> slab;
  for (size_t i = 0; i < v.object.size(); ++i)
    if (std::abs(v.object[i].x() - centre.x()) <= gripper_.finger_breadth / 2 &&
        std::abs(v.object[i].y() - centre.y()) <= gripper_.max_width / 2)
      slab.push_back(static_cast<int>(i));
  auto y = [&](int i) { return v.object[i].y(); };
  std::sort(slab.begin(), slab.end(), [&](int i, int j) { return y(i) != y(j) ? y(i) < y(j) : i < j; });
  std::vector<int> piece;
  for (size_t s = 0; s < slab.size();) {
    piece.clear();
    size_t e = s;
    while (e < slab.size() && (e == s || y(slab[e]) - y(slab[e - 1]) <= config_.gap)) piece.push_back(slab[e++]);
    s = e;
    if (y(piece.front()) <= centre.y() + 0.01 && y(piece.back()) >= centre.y() - 0.01) return place(v, piece, grasp);
  }
  return false;
}

bool sameGrasp(const Pose& a, const Pose& b, double within) {
  if ((a.translation() - b.translation()).norm() >= within) return false;  // the cheap part first
  return std::min(poseDistance(a, b, kGraspRotationWeight), poseDistance(flippedGrasp(a), b, kGraspRotationWeight)) < within;
}

}  // namespace handover
