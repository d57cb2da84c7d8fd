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

struct RgbdFrame {
  static constexpr int32_t kBackground = -1;

  CameraIntrinsics intrinsics;
  // Camera pose in the robot base frame, optical convention: x right, y down, z forward.
  Pose T_base_camera = Pose::Identity();
  std::vector<uint8_t> rgb;            // width * height * 3, row-major, top row first
  std::vector<float> depth;            // metres along the optical axis; 0 where nothing was hit
  std::vector<int32_t> segmentation;   // per-pixel object id, kBackground where nothing; empty if not rendered
  double time = 0.0;                   // s, capture time

  int index(int u, int v) const { return v * intrinsics.width + u; }
};

}  // namespace handover
