#pragma once
// Off-screen RGBD camera of the simulated world (OSMesa, no display): colour, metric depth, per-geom
// segmentation, intrinsics and extrinsics. Segmentation ids are MuJoCo geom ids.
#include <string>
#include <vector>

#include "perception/rgbd_frame.h"
#include "sim/mujoco/osmesa_context.h"
#include "sim/mujoco/world.h"

namespace handover {

struct RenderOptions {
  bool segmentation = true;  // a second render pass
  bool shadows = false;      // several times slower on llvmpipe
};

class RgbdCamera final {
 public:
  // `world` must outlive the camera; the image must fit the model's <visual><global offwidth offheight>.
  RgbdCamera(World& world, const std::string& camera_name, int width, int height, RenderOptions options = {});
  ~RgbdCamera();
  RgbdCamera(const RgbdCamera&) = delete;
  RgbdCamera& operator=(const RgbdCamera&) = delete;

  bool capture(RgbdFrame& frame);
  // Renders only the pixels of `region` (the same pixels as the full image's, by an off-axis frustum
  // over that part of the image); the rest of the frame is left without returns. The renderer's cost
  // follows the pixels drawn: a vision stack that reads only a region of interest need not pay for all.
  bool capture(RgbdFrame& frame, const PixelRect& region);
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  Pose cameraPose() const;  // T_base_camera, optical convention (x right, y down, z forward)

 private:
  void readRows(const PixelRect& r, bool with_depth);

  World& world_;
  int camera_id_;
  RenderOptions options_;
  CameraIntrinsics intrinsics_;
  OsmesaContext gl_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  std::vector<unsigned char> rgb_raw_;  // bottom-up rows, as OpenGL reads them
  std::vector<float> depth_raw_;
};

}  // namespace handover
