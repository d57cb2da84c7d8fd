#include "sim/mujoco/rgbd_camera.h"

#include <algorithm>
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

void RgbdCamera::readRows(const PixelRect& r, bool with_depth) {
  const mjrRect viewport{0, 0, r.width(), r.height()};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_raw_.data(), with_depth ? depth_raw_.data() : nullptr, viewport, &context_);
}

bool RgbdCamera::capture(RgbdFrame& frame) { return capture(frame, PixelRect{0, 0, intrinsics_.width, intrinsics_.height}); }

bool RgbdCamera::capture(RgbdFrame& frame, const PixelRect& region) {
  const mjModel* m = world_.model();
  const int w = intrinsics_.width, h = intrinsics_.height;
  const PixelRect r{std::clamp(region.u0, 0, w), std::clamp(region.v0, 0, h), std::clamp(region.u1, 0, w), std::clamp(region.v1, 0, h)};
  frame.intrinsics = intrinsics_;
  frame.T_base_camera = cameraPose();
  frame.time = world_.time();
  frame.valid = r;
  frame.rgb.assign(static_cast<size_t>(w) * h * 3, 0);
  frame.depth.assign(static_cast<size_t>(w) * h, 0.0f);
  if (!options_.segmentation) frame.segmentation.clear();
  else frame.segmentation.assign(static_cast<size_t>(w) * h, RgbdFrame::kBackground);
  if (r.empty()) return true;

  gl_.makeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjv_updateScene(m, world_.data(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  scene_.flags[mjRND_SHADOW] = options_.shadows;
  // The frustum of the region: the full image's near-plane extent [bottom, top] spans h rows of square
  // pixels; the region's rows and columns cut it (MuJoCo sets left and right from the centre and the
  // viewport's aspect).
  for (int i = 0; i < 2; ++i) {
    mjvGLCamera& cam = scene_.camera[i];
    const double pixel = (cam.frustum_top - cam.frustum_bottom) / h;
    const double left = cam.frustum_center - 0.5 * w * pixel;
    const double top = cam.frustum_top;
    cam.frustum_top = static_cast<float>(top - r.v0 * pixel);
    cam.frustum_bottom = static_cast<float>(top - r.v1 * pixel);
    cam.frustum_center = static_cast<float>(left + 0.5 * (r.u0 + r.u1) * pixel);
  }
  readRows(r, true);

  // OpenGL depth in [0, 1] to metres along the optical axis; the far plane means no return.
  const double extent = m->stat.extent;
  const double znear = m->vis.map.znear * extent, zfar = m->vis.map.zfar * extent;
  const int rw = r.width(), rh = r.height();
  for (int row = 0; row < rh; ++row) {
    const int src_row = rh - 1 - row, v = r.v0 + row;
    std::memcpy(&frame.rgb[(static_cast<size_t>(v) * w + r.u0) * 3], &rgb_raw_[static_cast<size_t>(src_row) * rw * 3], rw * 3);
    const float* src = &depth_raw_[static_cast<size_t>(src_row) * rw];
    float* dst = &frame.depth[static_cast<size_t>(v) * w + r.u0];
    for (int u = 0; u < rw; ++u) {
      const double dd = src[u];
      dst[u] = dd >= 1.0 ? 0.0f : static_cast<float>(znear / (1.0 - dd * (1.0 - znear / zfar)));
    }
  }

  if (!options_.segmentation) return true;
  scene_.flags[mjRND_SEGMENT] = 1;
  scene_.flags[mjRND_IDCOLOR] = 1;
  readRows(r, false);
  scene_.flags[mjRND_SEGMENT] = 0;
  scene_.flags[mjRND_IDCOLOR] = 0;
  for (int row = 0; row < rh; ++row) {
    const unsigned char* src = &rgb_raw_[static_cast<size_t>(rh - 1 - row) * rw * 3];
    int32_t* dst = &frame.segmentation[static_cast<size_t>(r.v0 + row) * w + r.u0];
    for (int u = 0; u < rw; ++u) {
      const int id = src[3 * u] | (src[3 * u + 1] << 8) | (src[3 * u + 2] << 16);
      if (id > 0 && id <= scene_.ngeom && scene_.geoms[id - 1].objtype == mjOBJ_GEOM) dst[u] = scene_.geoms[id - 1].objid;
    }
  }
  return true;
}

}  // namespace handover
