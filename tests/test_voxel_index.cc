// VoxelIndex: radius queries, nearest point and the any-within test agree with brute force.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "perception/vision/voxel_index.h"

namespace handover {
namespace {

std::vector<Eigen::Vector3d> randomPoints(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::vector<Eigen::Vector3d> p(n);
  for (auto& x : p) x = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

TEST(VoxelIndex, QueriesMatchBruteForce) {
  const std::vector<Eigen::Vector3d> points = randomPoints(3000, 1), probes = randomPoints(300, 2);
  for (double cell : {0.01, 0.03}) {
    VoxelIndex index(cell);
    index.build(points);
    for (double radius : {0.5 * cell, cell, 2.5 * cell}) {
      for (const Eigen::Vector3d& p : probes) {
        std::set<int> found, truth;
        index.forEachWithin(p, radius, [&](int i) { found.insert(i); });
        int nearest = -1;
        double best = radius;
        bool tie = false;
        for (int i = 0; i < static_cast<int>(points.size()); ++i) {
          const double d = (points[i] - p).norm();
          if (d <= radius) truth.insert(i);
          if (d < best) best = d, nearest = i, tie = false;
          else if (d == best) tie = true;
        }
        ASSERT_EQ(found, truth) << "cell " << cell << " radius " << radius;
        EXPECT_EQ(index.anyWithin(p, radius), !truth.empty());
        if (tie) continue;
        double d = -1;
        EXPECT_EQ(index.nearest(p, radius, &d), nearest);
        if (nearest >= 0) {
          EXPECT_NEAR(d, best, 1e-12);
        }
      }
    }
  }
}

TEST(VoxelIndex, EmptyAndNegativeCoordinates) {
  VoxelIndex index(0.01);
  EXPECT_FALSE(index.anyWithin(Eigen::Vector3d::Zero(), 1));
  const std::vector<Eigen::Vector3d> none;
  index.build(none);
  EXPECT_EQ(index.nearest(Eigen::Vector3d::Zero(), 1), -1);
  const std::vector<Eigen::Vector3d> one{{-0.005, -0.005, -0.005}};  // just below zero in every axis
  index.build(one);
  EXPECT_EQ(index.nearest(Eigen::Vector3d(0.001, 0.001, 0.001), 0.02), 0);
}

}  // namespace
// Every point is a member of exactly one cell, and each cell's `around` holds every point within one cell
// size of each member (negative coordinates included: the key decode must undo the offset).
TEST(VoxelIndex, EachCellSeesItsMembersAndAllTheirNeighbours) {
  const std::vector<Eigen::Vector3d> points = randomPoints(2000, 3);
  const double cell = 0.02;
  VoxelIndex index(cell);
  index.build(points);
  std::vector<int> member_of(points.size(), 0);
  int cells = 0;
  index.forEachCell([&](const std::vector<int>& members, const std::vector<int>& around) {
    ++cells;
    const std::set<int> near(around.begin(), around.end());
    for (int m : members) {
      ++member_of[m];
      ASSERT_TRUE(near.count(m));
      for (int j = 0; j < static_cast<int>(points.size()); ++j) {
        if ((points[j] - points[m]).norm() <= cell) {
          ASSERT_TRUE(near.count(j)) << m << " misses " << j;
        }
      }
    }
  });
  EXPECT_GT(cells, 100);
  for (int n : member_of) EXPECT_EQ(n, 1);
}

}  // namespace handover
