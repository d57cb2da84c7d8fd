// Grasps on partial clouds: on a box seen from the camera's side, grasps close across its thin side,
// clear of the hand's points and the table; a cloud of three points gives none.
#include <gtest/gtest.h>

#include "perception/vision/cloud_filter.h"
#include "perception/vision/cloud_grasp_sampler.h"
#include "perception/vision/grasp_tracker.h"

namespace handover {
namespace {

const Eigen::Vector3d kCamera(0.1, -1.1, 0.9);

// What a camera on the robot's right sees of an axis-aligned box: the -y face, the top and the -x face.
std::vector<Eigen::Vector3d> visibleBox(const Pose& T, const Eigen::Vector3d& half) {
  std::vector<Eigen::Vector3d> p;
  const double s = 0.004;
  for (double a = -half.x(); a <= half.x() + 1e-9; a += s)
    for (double b = -half.z(); b <= half.z() + 1e-9; b += s) p.push_back(T * Eigen::Vector3d(a, -half.y(), b));
  for (double a = -half.x(); a <= half.x() + 1e-9; a += s)
    for (double b = -half.y(); b <= half.y() + 1e-9; b += s) p.push_back(T * Eigen::Vector3d(a, b, half.z()));
  for (double a = -half.y(); a <= half.y() + 1e-9; a += s)
    for (double b = -half.z(); b <= half.z() + 1e-9; b += s) p.push_back(T * Eigen::Vector3d(-half.x(), a, b));
  return voxelDownsample(p, 0.008);
}

Pose at(const Eigen::Vector3d& p, double yaw = 0) {
  Pose T = Pose::Identity();
  T.translation() = p;
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

TEST(CloudGraspSampler, GraspsOnABoxCloseAcrossItsThinSideClearOfHandAndTable) {
  // A 6 x 16 x 21 cm box (the cracker box) standing in front of the robot.
  const Eigen::Vector3d half(0.03, 0.08, 0.105);
  const std::vector<Eigen::Vector3d> box = visibleBox(at({0.6, 0, 0.3}), half);
  const std::vector<Eigen::Vector3d> normals = estimateNormals(box, 0.02, kCamera);
  // The hand holds it from below.
  std::vector<Eigen::Vector3d> hand;
  for (double x = 0.55; x <= 0.65; x += 0.008)
    for (double y = -0.05; y <= 0.05; y += 0.008) hand.push_back({x, y, 0.18});
  const CloudGraspSampler sampler;
  const std::vector<CloudGrasp> grasps = sampler.sample({box, normals, hand, {}, kCamera});
  ASSERT_GE(grasps.size(), 3u);
  for (const CloudGrasp& g : grasps) {
    const Eigen::Vector3d closing = g.T_base_grasp.linear().col(1), approach = g.T_base_grasp.linear().col(2);
    // Only the 6 cm side fits the 8 cm stroke: the closing direction is along x.
    EXPECT_GT(std::abs(closing.x()), 0.9) << closing.transpose();
    EXPECT_NEAR(g.width, 0.06, 0.01);
    EXPECT_GE(g.score, 0.0);
    EXPECT_LE(g.score, 1.0);
    // Nothing from below the hand or the table, nothing from behind.
    EXPECT_GT(g.T_base_grasp.translation().z(), 0.2);
    const Eigen::Vector3d outward = Eigen::Vector3d(g.T_base_grasp.translation().x(), g.T_base_grasp.translation().y(), 0).normalized();
    EXPECT_GE(approach.dot(outward), -0.2 - 1e-9);
  }
  // Scores sorted, no two the same grasp.
  for (size_t i = 1; i < grasps.size(); ++i) EXPECT_GE(grasps[i - 1].score, grasps[i].score);
  for (size_t i = 0; i < grasps.size(); ++i)
    for (size_t j = i + 1; j < grasps.size(); ++j) EXPECT_FALSE(sameGrasp(grasps[i].T_base_grasp, grasps[j].T_base_grasp, 0.03));
}

// The household box (7 x 12 x 9 cm) fits no 6 cm stroke; with the robot's arm in front of its +y half
// the camera sees a 5 cm piece, which must not pass for the object's width.
TEST(CloudGraspSampler, AnEndTheRobotHidesIsNotTheObjectsEnd) {
  const Eigen::Vector3d half(0.035, 0.06, 0.045);
  std::vector<Eigen::Vector3d> seen;
  for (const Eigen::Vector3d& p : visibleBox(at({0.6, 0, 0.35}), half))
    if (p.y() < -0.01) seen.push_back(p);
  const std::vector<Eigen::Vector3d> normals = estimateNormals(seen, 0.02, kCamera);
  GraspScene scene{seen, normals, {}, {}, kCamera};
  const CloudGraspSampler sampler;
  // Without knowing of the arm, the cut piece is taken for a thin object.
  const std::vector<CloudGrasp> fooled = sampler.sample(scene);
  int across_cut = 0;
  for (const CloudGrasp& g : fooled) across_cut += std::abs(g.T_base_grasp.linear().col(1).y()) > 0.9;
  EXPECT_GT(across_cut, 0);
  // The arm: everything at y > -0.01 behind it as the camera looks.
  scene.hidden_by_robot = [](const Eigen::Vector3d& p) { return p.y() > -0.01 && p.y() < 0.07 && p.z() > 0.25; };
  for (const CloudGrasp& g : sampler.sample(scene)) {
    EXPECT_LT(std::abs(g.T_base_grasp.linear().col(1).y()), 0.9) << "closes across the hidden end, width " << g.width;
  }
  std::printf("grasps across the cut: %d without the robot's occlusion, 0 with it\n", across_cut);
}

TEST(CloudGraspSampler, TooFewPointsGiveNoGrasps) {
  const std::vector<Eigen::Vector3d> three{{0.6, 0, 0.3}, {0.61, 0, 0.3}, {0.6, 0.01, 0.3}};
  EXPECT_TRUE(CloudGraspSampler().sample({three, estimateNormals(three, 0.02, kCamera), {}, {}, kCamera}).empty());
  EXPECT_TRUE(CloudGraspSampler().sample({}).empty());
}

TEST(GraspTracker, GraspsKeepTheirIdsAndFollowTheObjectAsItTurns) {
  const Eigen::Vector3d half(0.025, 0.025, 0.08);  // a bottle-like box
  const CloudGraspSampler sampler;
  GraspTracker tracker({}, sampler);
  std::vector<GraspCandidate> first;
  Pose T_first;
  int seen = 0;
  for (int k = 0; k <= 10; ++k) {
    // Turning 4 degrees and moving 5 mm per update, as the rotation scenario's hand does.
    const Pose T = at({0.6 + 0.005 * k, 0, 0.3}, 4.0 * M_PI / 180 * k);
    const std::vector<Eigen::Vector3d> cloud = visibleBox(T, half);
    const std::vector<GraspCandidate> grasps =
        tracker.update({cloud, estimateNormals(cloud, 0.02, kCamera), {}, {}, kCamera}, Eigen::Vector3d(k ? 0.005 : 0, 0, 0));
    ASSERT_FALSE(grasps.empty()) << "update " << k;
    EXPECT_LT(Eigen::AngleAxisd(tracker.objectPose().linear()).angle() - 4.0 * M_PI / 180 * k, 0.03) << "update " << k;
    if (k == 0) {
      first = grasps;
      T_first = T;
      continue;
    }
    // The first update's best grasp, when it fits this cloud, is carried with the object.
    const auto it = std::find_if(grasps.begin(), grasps.end(), [&](const GraspCandidate& g) { return g.id == first.front().id; });
    if (it == grasps.end()) continue;
    ++seen;
    const Pose expected = T * T_first.inverse() * first.front().T_base_grasp;
    EXPECT_LT((it->T_base_grasp.translation() - expected.translation()).norm(), 0.01) << "update " << k;
    EXPECT_LT(Eigen::AngleAxisd(it->T_base_grasp.linear().transpose() * expected.linear()).angle(), 0.1) << "update " << k;
  }
  EXPECT_GE(seen, 7);  // of 10 updates: a grasp may miss a cloud or two and is kept meanwhile
  // Unique ids, best score first.
  std::set<int> ids;
  for (const GraspCandidate& g : first) ids.insert(g.id);
  EXPECT_EQ(ids.size(), first.size());
  for (size_t i = 1; i < first.size(); ++i) EXPECT_GE(first[i - 1].score, first[i].score);
}

}  // namespace
}  // namespace handover
