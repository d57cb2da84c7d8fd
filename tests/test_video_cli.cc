// `handover video`: two methods side by side, as long as the longer episode plus the closing hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/videoio.hpp>

#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using handover::testing::runCli;

int framesOf(const fs::path& video, cv::Size* size = nullptr) {
  cv::VideoCapture cap(video.string(), cv::CAP_FFMPEG);
  if (!cap.isOpened()) return -1;
  int n = 0;
  cv::Mat f;
  while (cap.read(f)) {
    if (size) *size = f.size();
    ++n;
  }
  return n;
}

TEST(VideoCli, TwoPanelsSideBySideAsLongAsTheLongerEpisodePlusTheHold) {
  const fs::path dir = fs::temp_directory_path() / "handover_video_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_pepper_bottle_center_lying.yaml";
  const std::string common = " --scenario " + scenario + " --seed 1 --perception oracle";
  const auto r = runCli("video" + common + " --methods yang2021,attractor --width 160 --height 90 --out " + (dir / "both.mp4").string());
  ASSERT_EQ(r.code, 0) << r.out;
  // Each method alone, filmed by `run --record` at the same 30 fps of simulated time.
  int longest = 0;
  for (const char* m : {"yang2021", "attractor"}) {
    const fs::path alone = dir / (std::string(m) + ".mp4");
    const auto one = runCli("run" + common + " --method " + m + " --record " + alone.string());
    ASSERT_EQ(one.code, 0) << one.out;
    longest = std::max(longest, framesOf(alone));
  }
  ASSERT_GT(longest, 90) << "an episode of at least 3 s";
  cv::Size size;
  EXPECT_EQ(framesOf(dir / "both.mp4", &size), longest + 45) << "the longer film, then 1.5 s with both outcomes shown";
  EXPECT_EQ(size, cv::Size(320, 90)) << "two 160 x 90 panels in a row";
  EXPECT_NE(r.out.find("2 panels, " + std::to_string(longest + 45) + " frames"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(VideoCli, BadArgumentsExit2BeforeAnyEpisode) {
  const std::string scenario = std::string(HANDOVER_TEST_SCENES_DIR) + "/scenarios/location_pepper_bottle_center_lying.yaml";
  struct Case {
    std::string args, says;
    int code = 2;  // bad input; 3: an output that cannot be written
  };
  for (const Case& c : {Case{"--methods mpc,nope --out /tmp/handover_never.mp4", "nope: unknown method"},
                        Case{"--methods mpc,mpc --out /tmp/handover_never.mp4", "mpc named twice"},
                        Case{"--methods mpc --out /tmp/handover_never.avi", "expected a .mp4 file"},
                        Case{"--methods mpc --width 161 --out /tmp/handover_never.mp4", "must be even"},
                        Case{"--methods mpc --out /etc/hostname/x.mp4", "/etc/hostname", 3}}) {
    const auto r = runCli("video --scenario " + scenario + " " + c.args);
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists("/tmp/handover_never.mp4"));
}

}  // namespace
