#include "sim/oracle/mesh_grasps.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "sim/scenario/shape_distance.h"

namespace handover {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

std::vector<ObjectGrasp> sampleMeshGrasps(const ObjectSpec& object, const GripperGeometry& gripper, const GraspSamplingConfig& c) {
  const TriangleMesh& mesh = *object.mesh->surface;
  const std::vector<Eigen::Vector3d> open = gripper.surfacePoints(gripper.max_width);
  const double cos_cone = std::cos(kMeshGraspFrictionConeDeg * kPi / 180);
  const double max_depth = c.depths.empty() ? 0.0 : *std::max_element(c.depths.begin(), c.depths.end());
  const double max_width = gripper.max_width - c.stroke_margin;

  std::vector<double> cumulative;
  double total = 0;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) cumulative.push_back(total += mesh.faceArea(f));
  std::mt19937 rng(1);  // fixed: the same mesh gives the same grasps
  std::uniform_real_distribution<double> uniform(0, 1);

  const Pose identity = Pose::Identity();
  // Where the closing fingers first meet the convex pieces (what the simulator closes on): each finger's
  // inner face swept in from fully open, over its breadth and its length; the pads must meet them first,
  // not the finger above the pads. The width between the fingers when both touch, 0 if a finger meets
  // nothing or the wrong part first.
  auto closingWidth = [&](const Pose& T) {
    const Eigen::Vector3d y = T.linear().col(1);
    const double open_half = gripper.max_width / 2;
    double width = 0;
    for (double side : {-1.0, 1.0}) {
      double pad = -1, above = -1;  // the largest |y| at which the face meets a piece
      for (double x : {-0.5, 0.0, 0.5})
        for (double z : {0.0, 0.33, 0.67, 1.0, 1.4, 1.8}) {  // fractions of the pad length back from the tip
          const Eigen::Vector3d start = T * Eigen::Vector3d(x * gripper.finger_breadth, side * open_half,
                                                            gripper.finger_tip - z * gripper.pad_length);
          double t = open_half;
          for (const ObjectPart& part : object.parts) {
            const ConvexHull& h = *part.hull;
            // The sphere test: the segment start -> start - side * open_half * y misses the piece.
            const Eigen::Vector3d to = h.centre - start;
            const double along = std::clamp(to.dot(-side * y), 0.0, open_half);
            if ((to + side * along * y).norm() > h.radius) continue;
            t = std::min(t, h.rayEntry(start, -side * y));
          }
          if (t >= open_half) continue;
          double& best = z <= 1.0 ? pad : above;
          best = std::max(best, open_half - t);
        }
      if (pad < 0 || above > pad) return 0.0;
      width += pad;
    }
    return width;
  };
  // Closed to just short of that (pads 2 mm off), the rest of the gripper keeps 1 mm from the object: no
  // finger's side or tip meets a nearby wall first (the human lets go once both fingers touch).
  auto closesOnPadsOnly = [&](const Pose& T, double width) {
    const double inner = (width + 0.004) / 2;
    for (const Eigen::Vector3d& p : gripper.surfacePoints(width + 0.004, 0.005))
      if (std::abs(std::abs(p.y()) - inner) > 1e-9 && objectWithin(object, identity, T * p, 0.001)) return false;
    return true;
  };
  std::vector<ObjectGrasp> grasps;
  // Enough to thin out evenly to max_grasps: the samples are random, so stopping early keeps no bias.
  for (int s = 0; s < kMeshGraspSurfaceSamples && static_cast<int>(grasps.size()) < 3 * c.max_grasps; ++s) {
    const int f = static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), uniform(rng) * total) - cumulative.begin());
    if (f >= static_cast<int>(mesh.faces.size())) continue;
    double u = uniform(rng), v = uniform(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d p = mesh.corner(f, 0) + u * (mesh.corner(f, 1) - mesh.corner(f, 0)) + v * (mesh.corner(f, 2) - mesh.corner(f, 0));
    const Eigen::Vector3d n = mesh.faceNormal(f);
    const std::optional<RayHit> across = castRay(mesh, p, -n, 1e-6);
    if (!across || across->t > max_width || across->t < 1e-3) continue;
    if (n.dot(mesh.faceNormal(across->face)) > -cos_cone) continue;
    const Eigen::Vector3d q = p - across->t * n, centre = 0.5 * (p + q);
    const double quality = (-n.dot(mesh.faceNormal(across->face)) - cos_cone) / (1 - cos_cone);
    // Approach directions perpendicular to the closing line n.
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    for (int a = 0; a < c.around; ++a) {
      const double phi = 2 * kPi * a / c.around;
      const Eigen::Vector3d approach = std::cos(phi) * e1 + std::sin(phi) * e2;
      const std::optional<RayHit> behind = castRay(mesh, centre, -approach, 0);
      if (!behind || behind->t > max_depth) continue;
      // The pads' middle on the pair: the TCP lies padOffset further along the approach.
      const Pose T = tcpFrame(centre + gripper.padOffset() * approach, approach, n);
      if (!openGripperFits(object, T, gripper, open, c.clearance)) continue;
      const double width = closingWidth(T);
      // The pads close on the pair (hulls bridging a curved wall add a few mm), not on something wider first.
      if (width <= 0 || width > max_width || width > across->t + kMeshGraspWidthSlack || !closesOnPadsOnly(T, width)) continue;
      grasps.push_back({T, graspScore(quality, width, gripper), width});
    }
  }
  return grasps;
}

}  // namespace handover
