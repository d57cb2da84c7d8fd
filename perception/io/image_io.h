#pragma once
// Writes RGBD frames as images: colour PNG, depth as 16-bit PNG in millimetres, segmentation.
#include <cstdint>
#include <string>
#include <vector>

#include "perception/rgbd_frame.h"

namespace handover {

void writeColorPng(const RgbdFrame& frame, const std::string& path);
// 0 = no return; depths beyond 65.535 m saturate.
void writeDepthPng(const RgbdFrame& frame, const std::string& path);
// Each id gets a distinct colour (background black): for looking at.
void writeSegmentationPng(const RgbdFrame& frame, const std::string& path);
// 16-bit: id + 1, 0 = background: for reading back.
void writeSegmentationIdsPng(const RgbdFrame& frame, const std::string& path);
// 8-bit mask, 255 where `mask` is nonzero.
void writeMaskPng(const std::vector<uint8_t>& mask, int width, int height, const std::string& path);
// Points as an ASCII PLY file (x, y, z in metres).
void writePly(const std::vector<Eigen::Vector3d>& points, const std::string& path);

}  // namespace handover
