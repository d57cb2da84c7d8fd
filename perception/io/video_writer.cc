#include "perception/io/video_writer.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace handover {

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  cv::Mat bgr;
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps) : impl_(std::make_unique<Impl>()) {
  impl_->writer.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, cv::Size(width, height));
  if (!impl_->writer.isOpened()) throw std::runtime_error("cannot write video '" + path + "'");
}

VideoWriter::~VideoWriter() { impl_->writer.release(); }

void VideoWriter::write(const RgbdFrame& f) {
  const cv::Mat rgb(f.intrinsics.height, f.intrinsics.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::cvtColor(rgb, impl_->bgr, cv::COLOR_RGB2BGR);
  impl_->writer.write(impl_->bgr);
}

}  // namespace handover
