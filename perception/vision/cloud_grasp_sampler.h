#pragma once
// 6-DoF parallel-jaw grasps on a partial object point cloud (classic, in the manner of grasp pose
// detection): for each approach direction (top-down, from the robot's side and between) and each
// closing direction across it (the object's own axes, from its surface normals as seen: a box is closed
// across its faces, not its corners), a slab of the
// finger's breadth is slid across the object; the points
// in the slab are split along the closing direction where they leave gaps; each piece narrower than
// the open gripper is a candidate, the pads placed `depth` past its first surface and centred on it.
// Approaches come from the camera's side of the object: from the other side the gripper would meet
// surfaces first that the camera did not see (a face seen edge-on looks like a thin sheet from there).
// A candidate survives if its contacts are faces under the pads (or edges of faces the camera cannot
// see) and the open fingers and the hand body hold no object, hand or table point. Score in [0, 1]:
// contact faces seen at both ends or one, points under the pads (support), room left in the stroke.
#include <functional>
#include <optional>
#include <vector>

#include "controller/common/config_fields.h"
#include "perception/grasp.h"
#include "perception/gripper_geometry.h"

namespace handover {

struct CloudGraspConfig {
  double depth = 0.02;             // m the pads' middle goes past the first surface (or to mid-part)
  double stroke_margin = 0.01;     // m kept on each side: a piece must be twice this narrower than the
                                   // open gripper (its seen width is uncertain by about a voxel)
  double gap = 0.012;              // m along the closing direction that separates pieces
  double slab_step = 0.012;        // m between slabs across the object
  double axis_separation_deg = 15; // closing directions closer than this to another count once
  double clearance = 0.003;        // m kept between the open gripper and the object's points
  double hand_clearance = 0.015;   // m kept from the hand's points (as the oracle keeps from the hand)
  double table_height = 0.0;       // m
  double table_clearance = 0.01;   // m: no part of the gripper lower than this above the table
  double min_outward_approach = -0.2;  // as the oracle: no grasps approached from behind the object
  double end_probe = 0.01;         // m past each end of a piece where the robot must not hide the view
  // |normal . closing| at an end of the piece: at least face_alignment, a face under the pad (within the
  // friction cone, about 30 degrees); at most edge_alignment, edges of faces turned away; between, slanted.
  double face_alignment = 0.85, edge_alignment = 0.4;
  int min_points = 6;              // points between the fingers
  int max_grasps = 60;             // best first, after suppressing near-duplicates
};
void fields(ConfigFields& f, CloudGraspConfig& c);

// What grasps are generated on: the object's cloud with its normals (toward the camera), the hand's
// points, and where the hand may be that the camera cannot see (behind its visible surface).
struct GraspScene {
  std::vector<Eigen::Vector3d> object, normals, hand;
  std::function<bool(const Eigen::Vector3d&)> hidden_hand;  // may be empty: nothing hidden
  std::optional<Eigen::Vector3d> camera = std::nullopt;     // where the cloud was seen from
  // Whether the robot's body stands between the camera and a point (base frame): the object may go on
  // there unseen. May be empty: the robot hides nothing.
  std::function<bool(const Eigen::Vector3d&)> hidden_by_robot = nullptr;
};

struct CloudGrasp {
  Pose T_base_grasp = Pose::Identity();
  double score = 0;
  double width = 0;  // of the object between the pads, m
};

// Whether two parallel-jaw grasps are one: pose distance (m, plus kGraspRotationWeight m per rad) under
// `within`, either of a's flips.
bool sameGrasp(const Pose& a, const Pose& b, double within);

class CloudGraspSampler {
 public:
  explicit CloudGraspSampler(const CloudGraspConfig& config = {}, const GripperGeometry& gripper = {});

  // Candidates on `object` (with normals toward the camera), clear of `object`, `hand` and the table;
  // with parts > 1 only every parts-th gripper orientation, starting at `part` (spreading the search
  // over updates).
  std::vector<CloudGrasp> sample(const GraspScene& scene, int part = 0, int parts = 1) const;
  // Re-places a known grasp on the current cloud (centred and placed along its own axes); false if it no
  // longer fits or collides.
  bool refine(const GraspScene& scene, CloudGrasp& grasp) const;
  const CloudGraspConfig& config() const { return config_; }
  const GripperGeometry& gripper() const { return gripper_; }

 private:
  // The points in one gripper orientation's coordinates (columns of R: x, closing y, approach z),
  // with indices sorted by x for slab queries.
  struct View {
    Eigen::Matrix3d R;
    std::vector<Eigen::Vector3d> object, hand;
    std::vector<int> object_by_x, hand_by_x;
    bool sorted = true;
    const GraspScene* scene = nullptr;
  };
  View view(const Eigen::Matrix3d& R, const GraspScene& scene, bool sorted = true) const;
  // The candidate on `piece` (object indices) of view `v`; false if it does not fit or collides.
  bool place(const View& v, const std::vector<int>& piece, CloudGrasp& out) const;
  // Whether the open gripper with its TCP at `tcp` (view coordinates) holds a point or reaches the table.
  bool collides(const View& v, const Eigen::Vector3d& tcp) const;

  CloudGraspConfig config_;
  GripperGeometry gripper_;
  std::vector<Eigen::Vector3d> surface_;  // points on the open gripper's surfaces, TCP frame
};

}  // namespace handover
