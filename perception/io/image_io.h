#pragma once
// RGBD frames as image files' bytes (written whole by write_file.h): colour PNG, depth as 16-bit PNG in
// millimetres, segmentation.
#include <cstdint>
#include <string>
#include <vector>

#include "perception/rgbd_frame.h"

namespace handover {

std::string colorPng(const RgbdFrame& frame);
// 0 = no return; depths beyond 65.535 m saturate.
std::string depthPng(const RgbdFrame& frame);
// Each id gets a distinct colour (background black): for looking at.
std::string segmentationPng(const RgbdFrame& frame);
// 16-bit: id + 1, 0 = background: for reading back.
std::string segmentationIdsPng(const RgbdFrame& frame);
// 8-bit mask, 255 where `mask` is nonzero.
std::string maskPng(const std::vector<uint8_t>& mask, int width, int height);
// Points as an ASCII PLY file (x, y, z in metres).
std::string plyText(const std::vector<Eigen::Vector3d>& points);

}  // namespace handover
