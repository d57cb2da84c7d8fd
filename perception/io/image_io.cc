#include "perception/io/image_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace handover {
namespace {

void write(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error("could not write image '" + path + "'");
}

}  // namespace

void writeColorPng(const RgbdFrame& f, const std::string& path) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat bgr(h, w, CV_8UC3);
  for (int i = 0; i < w * h; ++i) {
    bgr.data[3 * i + 0] = f.rgb[3 * i + 2];
    bgr.data[3 * i + 1] = f.rgb[3 * i + 1];
    bgr.data[3 * i + 2] = f.rgb[3 * i + 0];
  }
  write(path, bgr);
}

void writeDepthPng(const RgbdFrame& f, const std::string& path) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat mm(h, w, CV_16UC1);
  auto* out = reinterpret_cast<uint16_t*>(mm.data);
  for (int i = 0; i < w * h; ++i) out[i] = static_cast<uint16_t>(std::clamp(std::lround(f.depth[i] * 1000.0), 0L, 65535L));
  write(path, mm);
}

void writeSegmentationPng(const RgbdFrame& f, const std::string& path) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat bgr(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int i = 0; i < w * h && i < static_cast<int>(f.segmentation.size()); ++i) {
    const int id = f.segmentation[i];
    if (id == RgbdFrame::kBackground) continue;
    const uint32_t hash = static_cast<uint32_t>(id + 1) * 2654435761u;  // spread ids over the colour cube
    bgr.data[3 * i + 0] = 64 + (hash & 0xbf);
    bgr.data[3 * i + 1] = 64 + ((hash >> 8) & 0xbf);
    bgr.data[3 * i + 2] = 64 + ((hash >> 16) & 0xbf);
  }
  write(path, bgr);
}

void writeMaskPng(const std::vector<uint8_t>& mask, int width, int height, const std::string& path) {
  if (mask.size() != static_cast<size_t>(width) * height) throw std::invalid_argument("writeMaskPng: mask size does not match the image");
  cv::Mat m(height, width, CV_8UC1);
  for (size_t i = 0; i < mask.size(); ++i) m.data[i] = mask[i] ? 255 : 0;
  write(path, m);
}

void writePly(const std::vector<Eigen::Vector3d>& points, const std::string& path) {
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const Eigen::Vector3d& p : points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  if (!out) throw std::runtime_error("could not write '" + path + "'");
}

void writeSegmentationIdsPng(const RgbdFrame& f, const std::string& path) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat ids(h, w, CV_16UC1, cv::Scalar(0));
  auto* out = reinterpret_cast<uint16_t*>(ids.data);
  for (int i = 0; i < w * h && i < static_cast<int>(f.segmentation.size()); ++i)
    out[i] = static_cast<uint16_t>(f.segmentation[i] + 1);
  write(path, ids);
}

}  // namespace handover
