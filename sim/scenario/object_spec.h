#pragma once
// A handover object as scene data (scenes/objects/NAME.yaml): collision primitives that a parallel
// gripper can grasp, or a mesh file with its convex pieces (mesh_object.h), mass, and the named ways a
// human holds it. No MuJoCo here: the grasp oracle and the scenario checks read the same description that
// handover_mjcf.cc turns into a MuJoCo body.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/common/types.h"
#include "sim/mesh/convex_hull.h"
#include "sim/mesh/triangle_mesh.h"

namespace handover {

struct ObjectPart {
  enum class Shape { kBox, kCylinder, kCapsule, kSphere, kConvex };
  Shape shape = Shape::kBox;
  // MuJoCo geom size: box half extents; cylinder and capsule (radius, half length, -); sphere (radius, -, -).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Pose T_object_part = Pose::Identity();  // cylinder and capsule axes along the part's z; identity for kConvex
  std::shared_ptr<const ConvexHull> hull;  // kConvex: a convex piece of a mesh, in the object frame
  double volume() const;
  // Lowest z of the part's surface when the object is at T_world_object.
  double lowestZ(const Pose& T_world_object) const;
};

// How a human holds the object: a hand posture and where the palm is, in the object frame.
// Palm frame: origin at the centre of the palmar surface, x from the wrist toward the fingertips,
// z out of the palm (toward the held object), y = z cross x.
struct HoldingWay {
  std::string name;
  std::string grip;                                       // a posture in scenes/human/hand.yaml
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();      // object frame: the point the palm centre faces
  Eigen::Vector3d palm_normal = Eigen::Vector3d::UnitZ(); // object frame: the palm's z
  Eigen::Vector3d fingers = Eigen::Vector3d::UnitX();     // object frame: the palm's x (orthogonalised)
  double standoff = 0;                                    // m from the palmar surface to `contact`
  Eigen::Vector3d object_rpy_deg = Eigen::Vector3d::Zero();  // default object orientation in the base frame

  Pose T_object_palm() const;
  // The default palm orientation in the base frame for this holding way.
  Eigen::Matrix3d R_world_palm() const;
};

// An object made from a mesh file: its surface (the visual, and where grasps and holdings are found) and
// its mass distribution; the collision pieces are the object's kConvex parts.
struct ObjectMesh {
  std::string file;  // as opened
  double scale = 1;
  std::shared_ptr<const TriangleMesh> surface;  // object frame, metres
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the centre of mass, object axes
};

struct ObjectSpec {
  std::string name;    // file stem
  std::string source;  // file path, for errors
  std::uint64_t fingerprint = 0;  // of the file's text
  double mass = 0;     // kg, spread over the parts by volume
  std::array<double, 4> rgba{0.7, 0.7, 0.7, 1};
  std::vector<ObjectPart> parts;
  std::vector<HoldingWay> holdings;  // the first is the default
  std::optional<ObjectMesh> mesh;    // set for an object file with `mesh:`

  const HoldingWay* findHolding(const std::string& name) const;
  std::string holdingNames() const;  // "a, b, c" for error messages
  double lowestZ(const Pose& T_world_object) const;
  double boundingRadius() const;  // from the object origin
};

// Loads scenes_dir/objects/NAME.yaml; unknown keys, bad shapes or sizes are InputErrors.
ObjectSpec loadObjectSpec(const std::string& scenes_dir, const std::string& name);
ObjectSpec loadObjectSpecFile(const std::string& path);
// The same from YAML text; `source` names it in errors and gives the object its name (the stem).
ObjectSpec loadObjectSpecText(const std::string& yaml, const std::string& source);
// Names of every object file in scenes_dir/objects, sorted.
std::vector<std::string> objectNames(const std::string& scenes_dir);

// Rotation from roll, pitch, yaw in degrees about the fixed x, y, z axes: R = Rz Ry Rx.
Eigen::Matrix3d rotationFromRpyDeg(const Eigen::Vector3d& rpy_deg);

}  // namespace handover
