#include "perception/vision/vision_stack.h"

#include <chrono>
#include <cmath>

#include "perception/vision/cloud_filter.h"

namespace handover {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// A point's depth map value at its pixel (camera coordinates); 0 off the image, behind the camera or
// where the map holds nothing.
float depthAt(const CameraIntrinsics& K, const std::vector<float>& depth, const Eigen::Vector3d& p) {
  if (p.z() <= 0.01 || depth.empty()) return 0;
  const int u = static_cast<int>(std::lround(K.cx + K.fx * p.x() / p.z())), v = static_cast<int>(std::lround(K.cy + K.fy * p.y() / p.z()));
  if (u < 0 || v < 0 || u >= K.width || v >= K.height) return 0;
  return depth[static_cast<size_t>(v) * K.width + u];
}

constexpr double kBehindRobot = 0.005;  // m behind the robot's surface that it hides

}  // namespace

void fields(ConfigFields& f, VisionConfig& c) {
  section(f, "segmentation", c.segmentation);
  f.field("voxel", c.voxel, 0.001, 0.05);
  f.field("outlier_radius", c.outlier_radius, 0.001, 0.1);
  f.field("outlier_neighbours", c.outlier_neighbours, 0, 100);
  f.field("normal_radius", c.normal_radius, 0.002, 0.1);
  f.field("hidden_hand_depth", c.hidden_hand_depth, 0, 1);
  f.field("min_cloud_points", c.min_cloud_points, 3, 100000);
  section(f, "grasps", c.grasps);
  section(f, "tracking", c.tracking);
}

VisionStack::VisionStack(const VisionConfig& config, const UrdfModel& urdf, const std::vector<std::string>& arm_joints)
    : config_(config),
      robot_(urdf, arm_joints),
      segmenter_(config.segmentation),
      sampler_(config.grasps),
      tracker_(config.tracking, sampler_) {}

void VisionStack::reset() {
  tracker_.reset();
  have_palm_ = false;
}

void VisionStack::segment(const RgbdFrame& frame, const Vec7& q, double gripper_width, const HandObservation& hand,
                          SegmentedFrame& out) {
  auto start = std::chrono::steady_clock::now();
  robot_.pose(q, gripper_width);
  segmenter_.segment(frame, hand, robot_, out.segmentation);
  out.time = frame.time;
  out.hand_tracked = hand.tracked;
  out.palm = hand.p_base_hand;
  out.intrinsics = frame.intrinsics;
  out.T_base_camera = frame.T_base_camera;
  timings_.segmentation = msSince(start);
}

std::vector<GraspCandidate> VisionStack::grasps(const SegmentedFrame& frame) {
  auto start = std::chrono::steady_clock::now();
  const VisionConfig& c = config_;
  cloud_.object = removeIsolated(voxelDownsample(frame.segmentation.object_points.points, c.voxel), c.outlier_radius,
                                 c.outlier_neighbours);
  cloud_.normals = estimateNormals(cloud_.object, c.normal_radius, frame.T_base_camera.translation());
  cloud_.hand = voxelDownsample(frame.segmentation.hand_points.points, c.voxel);
  cloud_.camera = frame.T_base_camera.translation();
  // Behind the hand's visible surface, as far as a hand reaches, the hand may be where the camera cannot see.
  const Pose T_camera_base = frame.T_base_camera.inverse();
  const CameraIntrinsics K = frame.intrinsics;
  const std::vector<float>& depth = frame.segmentation.hand_depth;
  const double reach = c.hidden_hand_depth;
  cloud_.hidden_hand = [T_camera_base, K, &depth, reach](const Eigen::Vector3d& p_base) {
    const Eigen::Vector3d p = T_camera_base * p_base;
    const float surface = depthAt(K, depth, p);
    return surface > 0 && p.z() > surface && p.z() < surface + reach;
  };
  const std::vector<float>& robot_depth = frame.segmentation.robot_depth;
  cloud_.hidden_by_robot = [T_camera_base, K, &robot_depth](const Eigen::Vector3d& p_base) {
    const Eigen::Vector3d p = T_camera_base * p_base;
    const float surface = depthAt(K, robot_depth, p);
    return surface > 0 && p.z() > surface + kBehindRobot;
  };
  timings_.cloud = msSince(start);
  start = std::chrono::steady_clock::now();
  std::vector<GraspCandidate> out;
  if (frame.hand_tracked && static_cast<int>(cloud_.object.size()) >= c.min_cloud_points) {
    const Eigen::Vector3d motion = have_palm_ ? Eigen::Vector3d(frame.palm - last_palm_) : Eigen::Vector3d::Zero();
    out = tracker_.update(cloud_, motion);
    last_palm_ = frame.palm;
    have_palm_ = true;
  }
  timings_.grasps = msSince(start);
  return out;
}

}  // namespace handover
