// The connectivity sweep against all pairs (the overlap LP itself: tests/polytope/test_deepest_point.cpp).
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "mapping/geometry/connectivity.hpp"
#include "tests/support/synthetic_map.hpp"

namespace topomap::mapping {
namespace {

TEST(UpdateConnectivity, SerpentineGridHasEightNeighbourEdges) {
  SyntheticMapOptions options;
  options.columns = 3;
  options.rows = 3;
  const TopoMap map = make_synthetic_map(options);
  // 3x3 grid: 6 horizontal + 6 vertical + 8 diagonal neighbour pairs.
  ASSERT_EQ(map.edges.size(), 20u);
  for (const OverlapEdge& edge : map.edges) {
    EXPECT_LT(edge.i, edge.j);
    EXPECT_TRUE(map.polytopes[edge.i].contains(edge.point_world, 1e-9));
    EXPECT_TRUE(map.polytopes[edge.j].contains(edge.point_world, 1e-9));
    EXPECT_NEAR(edge.depth, 1.0, 1e-9);  // boxes 10 m wide, 8 m apart: 2 m of overlap on x or y
  }
}

TEST(UpdateConnectivity, SweepFindsTheSameEdgesAsAllPairs) {
  SyntheticMapOptions options;
  options.columns = 12;
  options.rows = 1;
  TopoMap map = make_synthetic_map(options);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> place(0.0, 40.0);
  for (MapPolytope& p : map.polytopes) {  // scatter them so that some overlap deeply, some barely, most not
    const Eigen::Vector3d shift(place(random), place(random) * 0.5, place(random) * 0.05);
    p.b_world += p.A_world * shift;
    p.aabb_min += shift;
    p.aabb_max += shift;
  }
  update_connectivity(map, 0.05);
  std::set<std::pair<PolytopeId, PolytopeId>> expected;
  polytope::DeepestPointLp lp;
  for (const MapPolytope& p : map.polytopes)
    for (const MapPolytope& q : map.polytopes)
      if (p.id < q.id && overlap(p, q, lp).depth > 0.05) expected.insert({p.id, q.id});
  std::set<std::pair<PolytopeId, PolytopeId>> found;
  for (const OverlapEdge& edge : map.edges) found.insert({edge.i, edge.j});
  EXPECT_EQ(found, expected);
  EXPECT_GT(expected.size(), 3u);
}

TEST(UpdateConnectivity, RejectsNegativeDepth) {
  TopoMap map;
  EXPECT_THROW(update_connectivity(map, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace topomap::mapping
