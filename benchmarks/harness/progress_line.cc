#include "benchmarks/harness/progress_line.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace handover {

ProgressLine::ProgressLine(std::FILE* out) : ProgressLine(out, isatty(fileno(out)) == 1) {}

void ProgressLine::update(double done, const std::string& text) {
  any_ = true;
  if (terminal_) {
    std::fprintf(out_, "\r%s   ", text.c_str());
    std::fflush(out_);
    return;
  }
  const int step = static_cast<int>(std::floor(std::clamp(done, 0.0, 1.0) * 20 + 1e-9));
  last_ = text;
  pending_ = step <= printed_step_;
  if (pending_) return;
  printed_step_ = step;
  std::fprintf(out_, "%s\n", text.c_str());
  std::fflush(out_);
}

void ProgressLine::finish() {
  if (terminal_ && any_) std::fprintf(out_, "\n");
  if (!terminal_ && pending_) std::fprintf(out_, "%s\n", last_.c_str());
  pending_ = false;
  std::fflush(out_);
}

}  // namespace handover
