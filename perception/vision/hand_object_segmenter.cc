#include "perception/vision/hand_object_segmenter.h"

#include <algorithm>
#include <cmath>

#include "perception/vision/voxel_index.h"

namespace handover {

void fields(ConfigFields& f, SegmentationConfig& c) {
  section(f, "region", c.region);
  f.field("table_height", c.table_height, -2, 2);
  f.field("table_clearance", c.table_clearance, 0, 0.1);
  f.field("robot_margin", c.robot_margin, 0, 0.1);
  f.field("skin_hue_min_deg", c.skin_hue_min_deg, 0, 360);
  f.field("skin_hue_max_deg", c.skin_hue_max_deg, 0, 360);
  f.field("skin_saturation_min", c.skin_saturation_min, 0, 1);
  f.field("skin_saturation_max", c.skin_saturation_max, 0, 1);
  f.field("skin_value_min", c.skin_value_min, 0, 1);
  f.field("depth_jump", c.depth_jump, 0.001, 0.5);
  f.field("object_contact", c.object_contact, 0.001, 0.5);
  f.field("min_pixels", c.min_pixels, 1, 100000);
  f.field("hand_grow", c.hand_grow, 0, 50);
  f.require(c.skin_hue_min_deg < c.skin_hue_max_deg, "skin_hue_min_deg", "must be below skin_hue_max_deg");
  f.require(c.skin_saturation_min < c.skin_saturation_max, "skin_saturation_min", "must be below skin_saturation_max");
}

bool isSkin(const SegmentationConfig& c, uint8_t r, uint8_t g, uint8_t b) {
  const int max = std::max({r, g, b}), min = std::min({r, g, b});
  if (max < c.skin_value_min * 255 || max == min || max != r) return false;  // skin is red-dominant
  const double saturation = static_cast<double>(max - min) / max;
  if (saturation < c.skin_saturation_min || saturation > c.skin_saturation_max) return false;
  const double hue = 60.0 * (g - b) / (max - min);  // red sector: (-60, 60) degrees
  return hue >= c.skin_hue_min_deg && hue <= c.skin_hue_max_deg;
}

template <typename Keep>
void HandObjectSegmenter::keepComponents(const RgbdFrame& frame, Label label, Keep keep) {
  const int w = frame.intrinsics.width;
  const auto connected = [&](int a, int b) {
    return labels_[b] == label && component_[b] < 0 && std::abs(frame.depth[a] - frame.depth[b]) < config_.depth_jump;
  };
  int next = 0;
  for (int v = v0_; v < v1_; ++v)
    for (int u = u0_; u < u1_; ++u) {
      const int seed = frame.index(u, v);
      if (labels_[seed] != label || component_[seed] >= 0) continue;
      members_.clear();
      stack_.assign(1, seed);
      component_[seed] = next;
      while (!stack_.empty()) {
        const int i = stack_.back();
        stack_.pop_back();
        members_.push_back(i);
        const int iu = i % w, iv = i / w;
        if (iu > u0_ && connected(i, i - 1)) component_[i - 1] = next, stack_.push_back(i - 1);
        if (iu + 1 < u1_ && connected(i, i + 1)) component_[i + 1] = next, stack_.push_back(i + 1);
        if (iv > v0_ && connected(i, i - w)) component_[i - w] = next, stack_.push_back(i - w);
        if (iv + 1 < v1_ && connected(i, i + w)) component_[i + w] = next, stack_.push_back(i + w);
      }
      ++next;
      if (static_cast<int>(members_.size()) < config_.min_pixels || !keep(members_))
        for (int i : members_) labels_[i] = kNone;
    }
}

void HandObjectSegmenter::segment(const RgbdFrame& frame, const HandObservation& hand, const RobotBodyModel& robot,
                                  Segmentation& out) {
  const CameraIntrinsics& K = frame.intrinsics;
  const int w = K.width, h = K.height;
  const size_t n = static_cast<size_t>(w) * h;
  out.time = frame.time;
  out.width = w;
  out.height = h;
  out.hand_mask.assign(n, 0);
  out.object_mask.assign(n, 0);
  out.hand_pixels = out.object_pixels = 0;
  out.object_points = {};
  out.hand_points = {};
  out.hand_depth.assign(n, 0.0f);
  out.robot_depth.assign(n, 0.0f);
  if (!hand.tracked || frame.depth.size() != n || frame.rgb.size() != 3 * n || w < 1 || h < 1) return;

  // The region of interest: the image of the sphere around the palm.
  const SegmentationConfig& c = config_;
  const Pose T_camera_base = frame.T_base_camera.inverse();
  const Eigen::Vector3d palm_c = T_camera_base * hand.p_base_hand;
  if (!(palm_c.z() > 0.05)) return;  // behind or at the camera
  const PixelRect roi = handRegionRect(c.region, hand, K, frame.T_base_camera);
  const PixelRect valid = frame.valid.empty() ? PixelRect{0, 0, w, h} : frame.valid;  // empty: not said, all
  u0_ = std::max(roi.u0, valid.u0), u1_ = std::min(roi.u1, valid.u1);
  v0_ = std::max(roi.v0, valid.v0), v1_ = std::min(roi.v1, valid.v1);
  if (u1_ <= u0_ || v1_ <= v0_) return;
  // Per-pixel buffers at the frame's size, reset only in the region (the rest is never read).
  if (labels_.size() != n) labels_.assign(n, kNone), component_.assign(n, -1), rows_.assign(n, 0.0f);
  points_.resize(n);
  for (int v = v0_; v < v1_; ++v) {
    std::fill_n(&labels_[static_cast<size_t>(v) * w + u0_], u1_ - u0_, kNone);
    std::fill_n(&component_[static_cast<size_t>(v) * w + u0_], u1_ - u0_, -1);
  }

  // Label every pixel of the region: near the palm, above the table, off the robot; skin or not.
  // Depths a point of the region can have: the palm's, give or take the region's extent.
  double z_min = palm_c.z() - c.region.palm_radius, z_max = palm_c.z() + c.region.palm_radius;
  for (const auto& joint : {hand.p_base_wrist, hand.p_base_elbow})
    if (joint) {
      const double z = (T_camera_base * *joint).z();
      z_min = std::min(z_min, z - c.region.forearm_radius);
      z_max = std::max(z_max, z + c.region.forearm_radius);
    }
  const double robot_reach = robot.boundRadius() + c.robot_margin;
  for (int v = v0_; v < v1_; ++v)
    for (int u = u0_; u < u1_; ++u) {
      const int i = frame.index(u, v);
      const float z = frame.depth[i];
      if (!(z > 0) || z > z_max) continue;
      const Eigen::Vector3d p = frame.T_base_camera * deprojectPixel(K, u, v, z);
      const bool in_front = z < z_min;  // nearer than the region: only the robot matters there
      if (!in_front && (p.z() < c.table_height + c.table_clearance || !inHandRegion(c.region, hand, p))) continue;
      // The robot, in the region or in front of it: what it hides is unknown to the grasps.
      if ((p - robot.boundCentre()).norm() < robot_reach && robot.distance(p, c.robot_margin) < c.robot_margin) {
        out.robot_depth[i] = z;
        continue;
      }
      if (in_front) continue;
      points_[i] = p.cast<float>();
      const uint8_t* rgb = &frame.rgb[3 * static_cast<size_t>(i)];
      labels_[i] = isSkin(c, rgb[0], rgb[1], rgb[2]) ? kHand : kObject;
    }

  // The hand: skin components around the tracked palm, wrist and forearm.
  const Eigen::Vector3f palm = hand.p_base_hand.cast<float>();
  const Eigen::Vector3f wrist = hand.p_base_wrist.value_or(hand.p_base_hand).cast<float>();
  const Eigen::Vector3f elbow = hand.p_base_elbow.value_or(hand.p_base_wrist.value_or(hand.p_base_hand)).cast<float>();
  const auto nearArm = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f ab = elbow - wrist;
    const float t = ab.squaredNorm() > 0 ? std::clamp((p - wrist).dot(ab) / ab.squaredNorm(), 0.0f, 1.0f) : 0.0f;
    return (p - palm).norm() < 0.15f || (p - (wrist + t * ab)).norm() < 0.08f;
  };
  keepComponents(frame, kHand, [&](const std::vector<int>& members) {
    return std::any_of(members.begin(), members.end(), [&](int i) { return nearArm(points_[i]); });
  });

  // The object: foreground components that touch the hand.
  std::vector<Eigen::Vector3d> hand_points;
  for (int v = v0_; v < v1_; ++v)
    for (int u = u0_; u < u1_; ++u) {
      const int i = frame.index(u, v);
      if (labels_[i] == kHand) hand_points.push_back(points_[i].cast<double>());
    }
  VoxelIndex hand_index(c.object_contact);
  hand_index.build(hand_points);
  keepComponents(frame, kObject, [&](const std::vector<int>& members) {
    for (int i : members)
      if (hand_index.anyWithin(points_[i].cast<double>(), c.object_contact)) return true;
    return false;
  });

  // The hand's surface grown by a few pixels (separable min over the hand's depths).
  const int grow = c.hand_grow;
  std::vector<float>& rows = rows_;
  for (int v = std::max(0, v0_ - grow); v < std::min(h, v1_ + grow); ++v) std::fill_n(&rows[static_cast<size_t>(v) * w], w, 0.0f);
  auto nearer = [](float a, float b) { return a == 0 ? b : b == 0 ? a : std::min(a, b); };
  for (int v = v0_; v < v1_; ++v)
    for (int u = u0_; u < u1_; ++u) {
      const int i = frame.index(u, v);
      if (labels_[i] != kHand) continue;
      for (int du = -grow; du <= grow; ++du)
        if (u + du >= 0 && u + du < w) rows[i + du] = nearer(rows[i + du], frame.depth[i]);
    }
  for (int v = std::max(0, v0_ - grow); v < std::min(h, v1_ + grow); ++v)
    for (int u = std::max(0, u0_ - grow); u < std::min(w, u1_ + grow); ++u) {
      const float z = rows[frame.index(u, v)];
      if (z == 0) continue;
      for (int dv = -grow; dv <= grow; ++dv)
        if (v + dv >= 0 && v + dv < h) out.hand_depth[frame.index(u, v + dv)] = nearer(out.hand_depth[frame.index(u, v + dv)], z);
    }
  for (int v = v0_; v < v1_; ++v)
    for (int u = u0_; u < u1_; ++u) {
      const int i = frame.index(u, v);
      if (labels_[i] == kHand) {
        out.hand_mask[i] = 1;
        ++out.hand_pixels;
        out.hand_points.points.push_back(points_[i].cast<double>());
        out.hand_points.pixels.push_back(i);
      } else if (labels_[i] == kObject) {
        out.object_mask[i] = 1;
        ++out.object_pixels;
        out.object_points.points.push_back(points_[i].cast<double>());
        out.object_points.pixels.push_back(i);
      }
    }
}

}  // namespace handover
