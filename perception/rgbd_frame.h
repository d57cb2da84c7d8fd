#pragma once
// One RGBD frame with its calibration, as a camera driver (or the simulator) delivers it.
#include <cstdint>
#include <vector>

#include "controller/common/types.h"

namespace handover {

// Pinhole intrinsics in pixel units; pixel (u, v) is column u, row v from the top-left, and its centre
// is at (u, v): x_camera / z = (u - cx) / fx.
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

// A rectangle of pixels: columns [u0, u1), rows [v0, v1).
struct PixelRect {
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  int width() const { return u1 - u0; }
  int height() const { return v1 - v0; }
  bool empty() const { return u1 <= u0 || v1 <= v0; }
};

// The pixels a sphere (base frame) covers in the image, clipped to it; the whole image when the sphere
// reaches the camera, empty when it lies behind.
PixelRect sphereImageRect(const CameraIntrinsics& K, const Pose& T_base_camera, const Eigen::Vector3d& centre, double radius);

struct RgbdFrame {
  static constexpr int32_t kBackground = -1;

  CameraIntrinsics intrinsics;
  // Camera pose in the robot base frame, optical convention: x right, y down, z forward.
  Pose T_base_camera = Pose::Identity();
  std::vector<uint8_t> rgb;            // width * height * 3, row-major, top row first
  std::vector<float> depth;            // metres along the optical axis; 0 where nothing was hit
  std::vector<int32_t> segmentation;   // per-pixel object id, kBackground where nothing; empty if not rendered
  double time = 0.0;                   // s, capture time
  // The pixels rendered or read; outside it the frame holds no return (depth 0, black). Empty: all.
  PixelRect valid;

  int index(int u, int v) const { return v * intrinsics.width + u; }
};

}  // namespace handover
