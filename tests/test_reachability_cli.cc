// `handover reachability`: scores a CSV of poses with the learned model and the IK score; bad rows exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using handover::testing::runCli;

TEST(ReachabilityCli, WritesLearnedAndIkColumnsAndRefusesBadRows) {
  const fs::path dir = fs::temp_directory_path() / "handover_reachability_cli";
  fs::create_directories(dir);
  std::ofstream(dir / "poses.csv") << "x,y,z,qw,qx,qy,qz\n0.6,0,0.365,0,0.707106781,0.707106781,0\n1.5,0,0.3,1,0,0,0\n";
  auto r = runCli("reachability --poses " + (dir / "poses.csv").string() + " --out " + (dir / "out.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(dir / "out.csv");
  std::string header, reachable, beyond;
  std::getline(in, header);
  std::getline(in, reachable);
  std::getline(in, beyond);
  EXPECT_EQ(header, "x,y,z,qw,qx,qy,qz,learned,ik");
  auto last = [](const std::string& line, int k) {  // k-th field from the end
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    return std::stod(f[f.size() - 1 - k]);
  };
  EXPECT_GT(last(reachable, 0), 0.02) << "a grasp in front of the robot: IK reaches it";
  EXPECT_NEAR(last(reachable, 1), last(reachable, 0), 0.02) << "the model near the IK score";
  EXPECT_LT(last(beyond, 0), 0) << "1.5 m away: no IK solution, minus the pose distance";
  EXPECT_LT(last(beyond, 1), last(reachable, 1));
  for (const auto& [text, says] : std::vector<std::pair<std::string, std::string>>{
           {"x,y,z\n", "line 1: expected the header"},
           {"x,y,z,qw,qx,qy,qz\n0.6,0,nan,1,0,0,0\n", "line 2: field 3 'nan' is not a finite number"},
           {"x,y,z,qw,qx,qy,qz\n0.6,0,0.3,1,0,0\n", "line 2: expected 7 numbers"},
           {"x,y,z,qw,qx,qy,qz\n0.6,0,0.3,2,0,0,0\n", "line 2: the quaternion is not of unit length"}}) {
    std::ofstream(dir / "bad.csv") << text;
    r = runCli("reachability --poses " + (dir / "bad.csv").string() + " --out " + (dir / "never.csv").string());
    EXPECT_EQ(r.code, 2) << text << r.out;
    EXPECT_NE(r.out.find((dir / "bad.csv").string() + ": " + says), std::string::npos) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "never.csv"));
  fs::remove_all(dir);
}

}  // namespace
