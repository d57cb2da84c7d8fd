#include "perception/io/image_io.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace handover {
namespace {

std::string png(const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("PNG encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

std::string colorPng(const RgbdFrame& f) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat bgr(h, w, CV_8UC3);
  for (int i = 0; i < w * h; ++i) {
    bgr.data[3 * i + 0] = f.rgb[3 * i + 2];
    bgr.data[3 * i + 1] = f.rgb[3 * i + 1];
    bgr.data[3 * i + 2] = f.rgb[3 * i + 0];
  }
  return png(bgr);
}

std::string depthPng(const RgbdFrame& f) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat mm(h, w, CV_16UC1);
  auto* out = reinterpret_cast<uint16_t*>(mm.data);
  for (int i = 0; i < w * h; ++i) out[i] = static_cast<uint16_t>(std::clamp(std::lround(f.depth[i] * 1000.0), 0L, 65535L));
  return png(mm);
}

std::string segmentationPng(const RgbdFrame& f) {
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
  return png(bgr);
}

std::string maskPng(const std::vector<uint8_t>& mask, int width, int height) {
  if (mask.size() != static_cast<size_t>(width) * height) throw std::invalid_argument("maskPng: mask size does not match the image");
  cv::Mat m(height, width, CV_8UC1);
  for (size_t i = 0; i < mask.size(); ++i) m.data[i] = mask[i] ? 255 : 0;
  return png(m);
}

std::string plyText(const std::vector<Eigen::Vector3d>& points) {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const Eigen::Vector3d& p : points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  return out.str();
}

std::string segmentationIdsPng(const RgbdFrame& f) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat ids(h, w, CV_16UC1, cv::Scalar(0));
  auto* out = reinterpret_cast<uint16_t*>(ids.data);
  for (int i = 0; i < w * h && i < static_cast<int>(f.segmentation.size()); ++i)
    out[i] = static_cast<uint16_t>(f.segmentation[i] + 1);
  return png(ids);
}

}  // namespace handover
