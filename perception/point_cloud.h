#pragma once
// Deprojection of depth images to points in the robot base frame.
#include <vector>

#include "perception/rgbd_frame.h"

namespace handover {

struct PointCloud {
  std::vector<Eigen::Vector3d> points;  // robot base frame
  std::vector<int> pixels;              // index of the pixel each point came from
};

// Point in the camera's optical frame for pixel (u, v) at depth z.
inline Eigen::Vector3d deprojectPixel(const CameraIntrinsics& K, double u, double v, double z) {
  return Eigen::Vector3d((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z);
}

constexpr int kAllSegments = -2;

// Points of every pixel with a depth return; with `segment` != kAllSegments, only pixels of that id.
// `stride` keeps every stride-th row and column.
PointCloud toPointCloud(const RgbdFrame& frame, int segment = kAllSegments, int stride = 1);

}  // namespace handover
