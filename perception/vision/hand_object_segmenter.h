#pragma once
// Hand and object-in-hand segmentation of one RGBD frame (the paper's 9 Hz stage), classic: pixels whose
// points lie in the tracked hand's region (hand_region.h) are foreground; the robot's own pixels are removed by its posed body
// model, the table's by its known plane; skin-coloured pixels (hue and saturation of the hand's albedo,
// which shading by white light preserves) are the hand, the rest of the foreground that touches the hand
// is the object. Masks are cleaned by depth-aware connected components. Reads only the frame, its
// calibration, the robot's joint state and the tracker's hand keypoints.
#include <cstdint>
#include <vector>

#include "controller/common/config_fields.h"
#include "perception/hand_observation.h"
#include "perception/point_cloud.h"
#include "perception/rgbd_frame.h"
#include "perception/vision/hand_region.h"
#include "perception/vision/robot_body_model.h"

namespace handover {

struct SegmentationConfig {
  HandRegionConfig region;        // around the tracked palm and forearm
  double table_height = 0.0;      // m: the table top in the base frame (where the robot is mounted)
  double table_clearance = 0.006; // m above it that still counts as table
  double robot_margin = 0.012;    // m: points this close to the robot's surface are the robot's
  // Skin: red-dominant pixels of the hand albedo's hue (0.86, 0.68, 0.56: 24 degrees, saturation 0.35),
  // widened for highlights, where the clamped colour drifts toward white (lower saturation, higher hue);
  // bounds from the renders of the location suite's centre scenarios (tuning split): hand pixels have
  // hue 23-54, saturation 0.18-0.35, value >= 0.40; the darkest object of similar hue (the pepper bottle)
  // value <= 0.33, the banana saturation >= 0.63.
  double skin_hue_min_deg = 15, skin_hue_max_deg = 60;
  double skin_saturation_min = 0.12, skin_saturation_max = 0.45;
  double skin_value_min = 0.36;   // of full scale
  double depth_jump = 0.015;      // m between neighbouring pixels of one surface
  double object_contact = 0.04;   // m: an object component must come this close to the hand
  int min_pixels = 25;            // smaller components are noise
  int hand_grow = 3;              // pixels the hand's depth surface is grown by
};
void fields(ConfigFields& f, SegmentationConfig& c);

struct Segmentation {
  double time = -1;                  // the frame's
  int width = 0, height = 0;
  std::vector<uint8_t> hand_mask;    // width * height, 1 = the hand (and forearm)
  std::vector<uint8_t> object_mask;  // 1 = the object in hand
  int hand_pixels = 0, object_pixels = 0;
  PointCloud object_points;          // base frame, every object pixel
  PointCloud hand_points;            // base frame, every hand pixel
  // The hand's visible surface depth around its pixels (the mask grown by `hand_grow` pixels, the nearest
  // hand depth around), 0 elsewhere: what lies behind it may be hidden hand.
  std::vector<float> hand_depth;
  // The robot's depth at its pixels in the region of interest, 0 elsewhere: behind it the camera sees nothing.
  std::vector<float> robot_depth;
};

class HandObjectSegmenter {
 public:
  // `robot` is posed by the caller for the frame's joint state.
  explicit HandObjectSegmenter(const SegmentationConfig& config = {}) : config_(config) {}
  // Empty masks when the hand is not tracked or nothing is found; never throws on image content.
  void segment(const RgbdFrame& frame, const HandObservation& hand, const RobotBodyModel& robot, Segmentation& out);
  const SegmentationConfig& config() const { return config_; }

 private:
  enum Label : uint8_t { kNone = 0, kHand = 1, kObject = 2 };
  // Keeps the components of `label` (depth-connected) that satisfy `keep`, sets the rest to kNone.
  template <typename Keep>
  void keepComponents(const RgbdFrame& frame, Label label, Keep keep);

  SegmentationConfig config_;
  std::vector<uint8_t> labels_;
  std::vector<Eigen::Vector3f> points_;  // base frame per pixel of the region of interest
  std::vector<int> component_, stack_, members_;
  std::vector<float> rows_;  // the hand's depth grown along rows
  int u0_ = 0, u1_ = 0, v0_ = 0, v1_ = 0;  // region of interest, [u0, u1) x [v0, v1)
};

// Skin test on one 8-bit RGB pixel.
bool isSkin(const SegmentationConfig& c, uint8_t r, uint8_t g, uint8_t b);

}  // namespace handover
