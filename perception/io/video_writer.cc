#include "perception/io/video_writer.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <filesystem>
#include <stdexcept>

#include "controller/common/write_file.h"

namespace handover {

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  cv::Mat bgr;
  std::filesystem::path path, tmp;
  int frames = 0;
  bool finished = false;
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->tmp = temporaryPath(path);
  impl_->writer.open(impl_->tmp.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, cv::Size(width, height));
  if (!impl_->writer.isOpened()) throw OutputError("cannot write " + path + ": the video encoder could not open it");
}

VideoWriter::~VideoWriter() {
  if (impl_->finished) return;
  impl_->writer.release();
  std::error_code ec;
  std::filesystem::remove(impl_->tmp, ec);
}

void VideoWriter::finish() {
  impl_->writer.release();
  std::error_code ec;
  const auto size = std::filesystem::file_size(impl_->tmp, ec);
  if (ec || size == 0 || impl_->frames == 0) {
    std::filesystem::remove(impl_->tmp, ec);
    throw OutputError("cannot write " + impl_->path.string() + ": " + (impl_->frames ? "the encoder wrote nothing" : "no frames"));
  }
  renameIntoPlace(impl_->tmp, impl_->path);
  impl_->finished = true;
}

void VideoWriter::write(const RgbdFrame& f) {
  const cv::Mat rgb(f.intrinsics.height, f.intrinsics.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::cvtColor(rgb, impl_->bgr, cv::COLOR_RGB2BGR);
  impl_->writer.write(impl_->bgr);
  ++impl_->frames;
}

}  // namespace handover
