#include "sim/mujoco/rgbd_camera.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "controller/common/input_error.h"

namespace handover {

RgbdCamera::RgbdCamera(World& world, const std::string& camera_name, int width, int height, RenderOptions options)
    : world_(world), camera_id_(world.id(mjOBJ_CAMERA, camera_name)), options_(options), gl_(width, height) {
  const mjModel* m = world.model();
  if (width < 1 || height < 1 || width > m->vis.global.offwidth || height > m->vis.global.offheight)
    throw InputError("camera '" + camera_name + "'", "resolution",
                     std::to_string(width) + "x" + std::to_string(height) + " does not fit the model's off-screen buffer " +
                         std::to_string(m->vis.global.offwidth) + "x" + std::to_string(m->vis.global.offheight));
  const double fovy = m->cam_fovy[camera_id_] * M_PI / 180.0;
  intrinsics_.width = width;
  intrinsics_.height = height;
  intrinsics_.fy = 0.5 * height / std::tan(fovy / 2);
  intrinsics_.fx = intrinsics_.fy;  // square pixels: MuJoCo derives the horizontal extent from the aspect
  intrinsics_.cx = 0.5 * width - 0.5;
  intrinsics_.cy = 0.5 * height - 0.5;

  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, 4000);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id_;
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjr_makeContext(m, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo: off-screen rendering unavailable");
  rgb_raw_.resize(static_cast<size_t>(width) * height * 3);
  depth_raw_.resize(static_cast<size_t>(width) * height);
}

RgbdCamera::~RgbdCamera() {
  gl_.makeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

Pose RgbdCamera::cameraPose() const {
  const mjData* d = world_.data();
  Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->cam_xmat + 9 * camera_id_);
  R.col(1) *= -1;  // MuJoCo cameras look along -z with y up; optical frames look along +z with y down
  R.col(2) *= -1;
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * camera_id_);
  return T;
}

void RgbdCamera::readRows(bool with_depth) {
  const mjrRect viewport{0, 0, intrinsics_.width, intrinsics_.height};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_raw_.data(), with_depth ? depth_raw_.data() : nullptr, viewport, &context_);
}

bool RgbdCamera::capture(RgbdFrame& frame) {
  const mjModel* m = world_.model();
  const int w = intrinsics_.width, h = intrinsics_.height;
  gl_.makeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjv_updateScene(m, world_.data(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  scene_.flags[mjRND_SHADOW] = options_.shadows;
  readRows(true);

  frame.intrinsics = intrinsics_;
  frame.T_base_camera = cameraPose();
  frame.time = world_.time();
  frame.rgb.resize(static_cast<size_t>(w) * h * 3);
  frame.depth.resize(static_cast<size_t>(w) * h);
  // OpenGL depth in [0, 1] to metres along the optical axis; the far plane means no return.
  const double extent = m->stat.extent;
  const double znear = m->vis.map.znear * extent, zfar = m->vis.map.zfar * extent;
  for (int v = 0; v < h; ++v) {
    const int src_row = h - 1 - v;
    std::memcpy(&frame.rgb[static_cast<size_t>(v) * w * 3], &rgb_raw_[static_cast<size_t>(src_row) * w * 3], w * 3);
    const float* src = &depth_raw_[static_cast<size_t>(src_row) * w];
    float* dst = &frame.depth[static_cast<size_t>(v) * w];
    for (int u = 0; u < w; ++u) {
      const double dd = src[u];
      dst[u] = dd >= 1.0 ? 0.0f : static_cast<float>(znear / (1.0 - dd * (1.0 - znear / zfar)));
    }
  }

  if (!options_.segmentation) {
    frame.segmentation.clear();
    return true;
  }
  scene_.flags[mjRND_SEGMENT] = 1;
  scene_.flags[mjRND_IDCOLOR] = 1;
  readRows(false);
  scene_.flags[mjRND_SEGMENT] = 0;
  scene_.flags[mjRND_IDCOLOR] = 0;
  frame.segmentation.resize(static_cast<size_t>(w) * h);
  for (int v = 0; v < h; ++v) {
    const unsigned char* src = &rgb_raw_[static_cast<size_t>(h - 1 - v) * w * 3];
    int32_t* dst = &frame.segmentation[static_cast<size_t>(v) * w];
    for (int u = 0; u < w; ++u) {
      const int id = src[3 * u] | (src[3 * u + 1] << 8) | (src[3 * u + 2] << 16);
      dst[u] = RgbdFrame::kBackground;
      if (id > 0 && id <= scene_.ngeom && scene_.geoms[id - 1].objtype == mjOBJ_GEOM) dst[u] = scene_.geoms[id - 1].objid;
    }
  }
  return true;
}

}  // namespace handover
