#include "perception/io/side_by_side_video.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "perception/io/video_writer.h"

namespace handover {
namespace {

void banner(cv::Mat& panel, int row, const std::string& text, const cv::Scalar& colour, double scale) {
  const int font = cv::FONT_HERSHEY_SIMPLEX, thickness = scale > 0.6 ? 2 : 1;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
  const int line = size.height + baseline + 8, top = row * line;
  cv::rectangle(panel, cv::Rect(0, top, std::min(panel.cols, size.width + 12), line), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(panel, text, cv::Point(6, top + size.height + 4), font, scale, colour, thickness, cv::LINE_AA);
}

std::string clock(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t = %5.2f s", t);
  return buf;
}

}  // namespace

PanelFrame encodePanelFrame(const RgbdFrame& f, double t_s, const std::string& state) {
  const cv::Mat rgb(f.intrinsics.height, f.intrinsics.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  PanelFrame p;
  cv::imencode(".jpg", bgr, p.jpeg, {cv::IMWRITE_JPEG_QUALITY, 92});
  p.t_s = t_s;
  p.state = state;
  return p;
}

int writeSideBySide(const std::vector<Panel>& panels, int width, int height, double fps, const std::string& path,
                    double hold_s) {
  if (panels.empty()) throw std::invalid_argument("writeSideBySide: no panels");
  size_t longest = 0;
  for (const Panel& p : panels) {
    if (p.frames.empty()) throw std::invalid_argument("writeSideBySide: panel '" + p.title + "' has no frames");
    longest = std::max(longest, p.frames.size());
  }
  const int n = static_cast<int>(panels.size());
  const int cols = n <= 3 ? n : (n == 4 ? 2 : 3), rows = (n + cols - 1) / cols;
  VideoWriter video(path, cols * width, rows * height, fps);
  cv::Mat canvas(rows * height, cols * width, CV_8UC3);
  const double scale = width >= 480 ? 0.7 : 0.45;
  std::vector<cv::Mat> last(panels.size());
  RgbdFrame out;
  out.intrinsics.width = canvas.cols;
  out.intrinsics.height = canvas.rows;
  out.rgb.resize(canvas.total() * 3);
  const size_t total = longest + static_cast<size_t>(std::max(0.0, hold_s) * fps + 0.5);
  for (size_t k = 0; k < total; ++k) {
    canvas.setTo(cv::Scalar(0, 0, 0));
    for (int i = 0; i < n; ++i) {
      const Panel& p = panels[i];
      const bool ended = k >= p.frames.size();
      const PanelFrame& f = p.frames[std::min(k, p.frames.size() - 1)];
      if (!ended || last[i].empty()) {
        cv::Mat image = cv::imdecode(f.jpeg, cv::IMREAD_COLOR);
        if (image.cols != width || image.rows != height) cv::resize(image, image, cv::Size(width, height));
        last[i] = image;
      }
      cv::Mat cell = canvas(cv::Rect((i % cols) * width, (i / cols) * height, width, height));
      last[i].copyTo(cell);
      banner(cell, 0, p.title, cv::Scalar(255, 255, 255), scale);
      banner(cell, 1, f.state + "   " + clock(f.t_s), cv::Scalar(220, 220, 220), scale * 0.8);
      if (ended) banner(cell, 2, p.outcome, p.success ? cv::Scalar(80, 220, 80) : cv::Scalar(80, 80, 255), scale * 0.8);
    }
    cv::Mat rgb(canvas.rows, canvas.cols, CV_8UC3, out.rgb.data());
    cv::cvtColor(canvas, rgb, cv::COLOR_BGR2RGB);  // VideoWriter takes RGB frames
    video.write(out);
  }
  video.finish();
  return static_cast<int>(total);
}

}  // namespace handover
