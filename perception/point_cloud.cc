#include "perception/point_cloud.h"

#include <stdexcept>

namespace handover {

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
