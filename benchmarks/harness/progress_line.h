#pragma once
// A live progress line on stderr: rewritten in place on a terminal; in a log (CI, nohup, a pipe) one
// line per 5% of the work, so that logs stay readable instead of one line of carriage returns.
#include <cstdio>
#include <string>

namespace handover {

class ProgressLine {
 public:
  // `terminal`: whether `out` is one (by default: asked of the stream itself).
  explicit ProgressLine(std::FILE* out = stderr);
  ProgressLine(std::FILE* out, bool terminal) : out_(out), terminal_(terminal) {}
  // `done` in [0, 1] of the work, `text` what to say.
  void update(double done, const std::string& text);
  // Ends the line on a terminal; in a log, prints the last state if it was not printed.
  void finish();

 private:
  std::FILE* out_;
  bool terminal_;
  bool any_ = false;       // anything said yet
  int printed_step_ = -1;  // the last 5% step printed (logs)
  std::string last_;       // the last update, printed at finish() if its step was (logs)
  bool pending_ = false;
};

}  // namespace handover
