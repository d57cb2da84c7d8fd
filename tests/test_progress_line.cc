// The progress line: rewritten in place on a terminal, one line per 5% of the work in a log.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "benchmarks/harness/progress_line.h"

namespace handover {
namespace {

std::string said(bool terminal, int updates) {
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  {
    ProgressLine line(out, terminal);
    for (int i = 1; i <= updates; ++i) line.update(static_cast<double>(i) / updates, "step " + std::to_string(i));
    line.finish();
  }
  std::fclose(out);
  std::string s(buffer, size);
  std::free(buffer);
  return s;
}

int count(const std::string& s, char c) { return static_cast<int>(std::count(s.begin(), s.end(), c)); }

TEST(ProgressLine, ALogGetsOneLinePerFivePercent) {
  const std::string log = said(false, 1000);
  EXPECT_EQ(count(log, '\r'), 0);
  EXPECT_EQ(count(log, '\n'), 21);  // the first update, then 5%, 10%, ... 100%
  EXPECT_NE(log.find("step 50\n"), std::string::npos);
  EXPECT_NE(log.find("step 1000\n"), std::string::npos);
  // Fewer updates than steps: each one printed.
  EXPECT_EQ(count(said(false, 7), '\n'), 7);
}

TEST(ProgressLine, ATerminalGetsOneLineRewritten) {
  const std::string tty = said(true, 100);
  EXPECT_EQ(count(tty, '\r'), 100);
  EXPECT_EQ(count(tty, '\n'), 1);
  EXPECT_EQ(said(true, 0), "");
}

}  // namespace
}  // namespace handover
