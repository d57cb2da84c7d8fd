#include "sim/oracle/antipodal_grasps.h"

#include <cmath>

#include "sim/oracle/mesh_grasps.h"
#include "sim/scenario/shape_distance.h"

namespace handover {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Pose tcpFrame(const Eigen::Vector3d& p, const Eigen::Vector3d& approach, const Eigen::Vector3d& closing) {
  Pose T = Pose::Identity();
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d y = (closing - closing.dot(z) * z).normalized();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = p;
  return T;
}

namespace {

// Places along [-extent, extent], centre first.
std::vector<double> along(double extent, int n) {
  std::vector<double> s{0.0};
  if (extent <= 0) return s;
  for (int i = 1; i <= n / 2; ++i) {
    const double v = extent * i / (n / 2);
    s.push_back(v);
    s.push_back(-v);
  }
  return s;
}

struct Candidate {
  Pose T_part_tcp;
  double width, offset, extent;
};

// The pads' middle goes min(depth, half) past the approached surface (to the centre of thin parts);
// returns how far the TCP sits inside, from the part's centre toward the approach side.
double tcpInset(double half, double depth, double pad_offset) { return half - std::min(depth, half) - pad_offset; }

std::vector<Candidate> candidatesOnPart(const ObjectPart& part, double max_object_width, const GraspSamplingConfig& c,
                                        double depth, double pad_offset) {
  std::vector<Candidate> out;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& approach, const Eigen::Vector3d& closing, double width,
                 double offset, double extent) {
    if (width <= max_object_width) out.push_back({tcpFrame(p, approach, closing), width, offset, extent});
  };
  const Eigen::Vector3d h = part.size;
  switch (part.shape) {
    case ObjectPart::Shape::kBox:
      for (int k = 0; k < 3; ++k)        // closing across axis k
        for (int j = 0; j < 3; ++j) {    // approaching along axis j
          if (j == k) continue;
          const int m = 3 - j - k;       // sliding along axis m
          const double extent = std::max(h[m] - 0.01, 0.0);
          for (double side : {1.0, -1.0})
            for (double s : along(extent, c.positions))
              add(side * I.col(j) * tcpInset(h[j], depth, pad_offset) + s * I.col(m), -side * I.col(j), I.col(k), 2 * h[k], s, extent);
        }
      break;
    case ObjectPart::Shape::kCylinder:
    case ObjectPart::Shape::kCapsule: {
      const double r = h.x(), half = h.y();
      const double ends = part.shape == ObjectPart::Shape::kCapsule ? r : 0.0;
      for (int a = 0; a < c.around; ++a) {
        const double phi = 2 * kPi * a / c.around;
        const Eigen::Vector3d u(std::cos(phi), std::sin(phi), 0);
        // Across the round body, from the side.
        const double extent = std::max(half - 0.01, 0.0);
        for (double s : along(extent, c.positions))
          add(u * tcpInset(r, depth, pad_offset) + s * I.col(2), -u, I.col(2).cross(u), 2 * r, s, extent);
        // Across the length at the rim (a plate, a coin), from the side.
        add(u * tcpInset(r, depth, pad_offset), -u, I.col(2), 2 * (half + ends), 0, 0);
      }
      // From either end, across the body.
      for (double side : {1.0, -1.0})
        for (int a = 0; a < 4; ++a) {
          const double phi = kPi * a / 4;
          add(side * I.col(2) * tcpInset(half + ends, depth, pad_offset), -side * I.col(2),
              Eigen::Vector3d(std::cos(phi), std::sin(phi), 0), 2 * r, 0, 0);
        }
      break;
    }
    case ObjectPart::Shape::kSphere:
      for (int j = 0; j < 3; ++j)
        for (double side : {1.0, -1.0})
          for (int k = 0; k < 3; ++k)
            if (k != j) add(side * I.col(j) * tcpInset(h.x(), depth, pad_offset), -side * I.col(j), I.col(k), 2 * h.x(), 0, 0);
      break;
    case ObjectPart::Shape::kConvex: break;  // mesh objects: sampled on their surface (mesh_grasps.h)
  }
  return out;
}

}  // namespace

bool openGripperFits(const ObjectSpec& object, const Pose& T, const GripperGeometry& gripper,
                     const std::vector<Eigen::Vector3d>& open_points, double clearance) {
  const Pose identity = Pose::Identity();
  for (const Eigen::Vector3d& p : open_points)
    if (objectWithin(object, identity, T * p, clearance)) return false;
  for (int i = -4; i <= 4; ++i)  // object between the pads, at their middle
    if (objectWithin(object, identity, T * Eigen::Vector3d(0, gripper.max_width / 2 * i / 4.0, -gripper.padOffset()), 0))
      return true;
  return false;
}

double graspScore(double quality, double width, const GripperGeometry& gripper) {
  return std::clamp(0.4 + 0.35 * quality + 0.25 * (1 - width / gripper.max_width), 0.0, 1.0);
}

std::vector<ObjectGrasp> sampleAntipodalGrasps(const ObjectSpec& object, const GripperGeometry& gripper,
                                               const GraspSamplingConfig& c) {
  const std::vector<Eigen::Vector3d> open = gripper.surfacePoints(gripper.max_width);
  std::vector<ObjectGrasp> grasps;
  if (object.mesh) {
    grasps = sampleMeshGrasps(object, gripper, c);
  } else {
    for (const ObjectPart& part : object.parts)
      for (double depth : c.depths)
        for (const Candidate& cand : candidatesOnPart(part, gripper.max_width - c.stroke_margin, c, depth, gripper.padOffset())) {
          const Pose T = part.T_object_part * cand.T_part_tcp;
          if (!openGripperFits(object, T, gripper, open, c.clearance)) continue;
          const double centred = cand.extent > 0 ? 1 - std::abs(cand.offset) / cand.extent : 1.0;
          grasps.push_back({T, graspScore(centred, cand.width, gripper), cand.width});
        }
  }
  if (static_cast<int>(grasps.size()) > c.max_grasps) {  // thin out evenly, keeping the order
    std::vector<ObjectGrasp> kept;
    for (int i = 0; i < c.max_grasps; ++i) kept.push_back(grasps[i * grasps.size() / c.max_grasps]);
    grasps.swap(kept);
  }
  return grasps;
}

void fields(ConfigFields& f, GraspSamplingConfig& c) {
  f.field("stroke_margin", c.stroke_margin, 0, 0.05);
  f.field("depths", c.depths, 1, 0, 0.05);
  f.field("clearance", c.clearance, 0, 0.05);
  f.field("positions", c.positions, 1, 100);
  f.field("around", c.around, 1, 360);
  f.field("max_grasps", c.max_grasps, 1, 100000);
}

}  // namespace handover
