// Voxel downsampling keeps real points, one per voxel, deterministically.
#include "mapping/odometry/voxel_filter.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "tests/support/random_vector.hpp"

namespace topomap::mapping {
namespace {

TEST(VoxelFilter, OnePointPerVoxelAndOnlyInputPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<Eigen::Vector3d> points(20000);
  for (auto& p : points) p = topomap::testing::random_vector(u, rng);
  const auto kept = voxel_downsample(points, 1.0);
  std::set<std::tuple<int, int, int>> voxels;
  for (const auto& k : kept) {
    EXPECT_TRUE(
        voxels.emplace(int(std::floor(k.x())), int(std::floor(k.y())), int(std::floor(k.z()))).second);
    EXPECT_NE(std::find(points.begin(), points.end(), k), points.end());
  }
  EXPECT_EQ(kept.size(), 1000u);  // 10 x 10 x 10 unit voxels, all occupied by 20 points on average
  EXPECT_EQ(kept, voxel_downsample(points, 1.0));
}

TEST(VoxelFilter, KeepsThePointNearestTheVoxelCentre) {
  const std::vector<Eigen::Vector3d> points = {{0.1, 0.1, 0.1}, {0.45, 0.55, 0.5}, {0.9, 0.9, 0.9}};
  const auto kept = voxel_downsample(points, 1.0);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], points[1]);
}

TEST(VoxelFilter, RangeLimits) {
  const std::vector<Eigen::Vector3d> points = {{0.2, 0, 0}, {5, 0, 0}, {50, 0, 0}, {-0.0, 0.0, 0.0}};
  const auto kept = voxel_downsample(points, 0.5, 0.5, 10.0);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], Eigen::Vector3d(5, 0, 0));
}

}  // namespace
}  // namespace topomap::mapping
