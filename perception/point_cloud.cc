#include "perception/point_cloud.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover {

PixelRect sphereImageRect(const CameraIntrinsics& K, const Pose& T_base_camera, const Eigen::Vector3d& centre, double radius) {
  const Eigen::Vector3d c = T_base_camera.inverse() * centre;
  PixelRect r{0, 0, K.width, K.height};
  if (c.z() + radius <= 0) return PixelRect{};
  if (c.z() - radius <= 0.05) return r;  // the sphere reaches the camera: everything
  // Bounds of the projected sphere, conservatively from its extreme rays at the nearest depth.
  const double reach_u = K.fx * radius / (c.z() - radius), reach_v = K.fy * radius / (c.z() - radius);
  const double u = K.cx + K.fx * c.x() / c.z(), v = K.cy + K.fy * c.y() / c.z();
  r.u0 = std::clamp(static_cast<int>(std::floor(u - reach_u)), 0, K.width);
  r.u1 = std::clamp(static_cast<int>(std::ceil(u + reach_u)) + 1, 0, K.width);
  r.v0 = std::clamp(static_cast<int>(std::floor(v - reach_v)), 0, K.height);
  r.v1 = std::clamp(static_cast<int>(std::ceil(v + reach_v)) + 1, 0, K.height);
  return r;
}

PointCloud toPointCloud(const RgbdFrame& frame, int segment, int stride) {
  const CameraIntrinsics& K = frame.intrinsics;
  if (stride < 1) throw std::invalid_argument("toPointCloud: stride must be at least 1");
  if (frame.depth.size() != static_cast<size_t>(K.width) * K.height)
    throw std::invalid_argument("toPointCloud: depth image size does not match the intrinsics");
  if (segment != kAllSegments && frame.segmentation.size() != frame.depth.size())
    throw std::invalid_argument("toPointCloud: a segment was asked for but the frame has no segmentation");
  PointCloud cloud;
  for (int v = 0; v < K.height; v += stride) {
    for (int u = 0; u < K.width; u += stride) {
      const int i = frame.index(u, v);
      const float z = frame.depth[i];
      if (!(z > 0)) continue;
      if (segment != kAllSegments && frame.segmentation[i] != segment) continue;
      cloud.points.push_back(frame.T_base_camera * deprojectPixel(K, u, v, z));
      cloud.pixels.push_back(i);
    }
  }
  return cloud;
}

}  // namespace handover
