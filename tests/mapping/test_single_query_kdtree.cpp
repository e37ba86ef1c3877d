// The k-d tree GICP searches in (mapping/odometry/single_query_kdtree.hpp) answers every k-nearest query
// exactly as PCL's own pcl::search::KdTree does: the same indices in the same order, the same squared
// distances, over clouds with non-finite points and over a given subset of indices.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mapping/odometry/single_query_kdtree.hpp"

namespace topomap::mapping {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr random_cloud(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  auto cloud = std::make_shared<Cloud>();
  for (std::size_t i = 0; i < n; ++i) cloud->push_back(pcl::PointXYZ(u(rng), u(rng), 0.1f * u(rng)));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const std::size_t i : {3u, 17u, 400u}) (*cloud)[i] = pcl::PointXYZ(nan, 0.0f, 0.0f);
  return cloud;
}

/// Both trees on `cloud` (and `indices`, when given) agree on random queries for several k.
void expect_same_answers(const Cloud::Ptr& cloud, const pcl::IndicesConstPtr& indices, std::mt19937& rng) {
  pcl::search::KdTree<pcl::PointXYZ> reference;
  detail::SingleQueryKdTree<pcl::PointXYZ> tree;
  reference.setInputCloud(cloud, indices);
  tree.setInputCloud(cloud, indices);
  std::uniform_real_distribution<float> u(-25.0f, 25.0f);
  for (int q = 0; q < 300; ++q) {
    const pcl::PointXYZ query(u(rng), u(rng), 0.1f * u(rng));
    for (const int k : {1, 5, 20, 100000}) {
      pcl::Indices expected_indices, indices_found;
      std::vector<float> expected_distances, distances_found;
      const int expected = reference.nearestKSearch(query, k, expected_indices, expected_distances);
      const int found = tree.nearestKSearch(query, k, indices_found, distances_found);
      ASSERT_EQ(found, expected) << "query " << q << ", k " << k;
      ASSERT_EQ(indices_found, expected_indices) << "query " << q << ", k " << k;
      ASSERT_EQ(distances_found, expected_distances) << "query " << q << ", k " << k;
    }
  }
}

TEST(SingleQueryKdTree, SameNeighboursAsPclsKdTree) {
  std::mt19937 rng(11);
  expect_same_answers(random_cloud(rng, 5000), nullptr, rng);
}

TEST(SingleQueryKdTree, SameNeighboursOverAGivenSubsetOfIndices) {
  std::mt19937 rng(12);
  const Cloud::Ptr cloud = random_cloud(rng, 3000);
  auto subset = std::make_shared<pcl::Indices>();
  for (pcl::index_t i = 0; i < 3000; i += 3) subset->push_back(i);  // includes the non-finite point 3
  expect_same_answers(cloud, subset, rng);
}

TEST(SingleQueryKdTree, AnEmptyCloudAnswersNothing) {
  detail::SingleQueryKdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(std::make_shared<Cloud>());
  pcl::Indices indices{7};
  std::vector<float> distances{1.0f};
  EXPECT_EQ(tree.nearestKSearch(pcl::PointXYZ(0, 0, 0), 5, indices, distances), 0);
  EXPECT_TRUE(indices.empty());
  EXPECT_TRUE(distances.empty());
}

}  // namespace
}  // namespace topomap::mapping
