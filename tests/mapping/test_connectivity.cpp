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

TEST(UpdateConnectivity, AnUpdateOfTheChangedPolytopesEqualsAFullOneAndTestsOnlyTheirPairs) {
  SyntheticMapOptions options;
  options.columns = 8;
  options.rows = 3;
  TopoMap map = make_synthetic_map(options);
  update_connectivity(map, 0.05);
  // Move the polytopes of the second half: some of their overlaps with the first half end, others begin.
  std::vector<bool> changed(map.polytopes.size(), false);
  for (std::size_t k = map.polytopes.size() / 2; k < map.polytopes.size(); ++k) {
    MapPolytope& p = map.polytopes[k];
    const Eigen::Vector3d shift(1.5, -2.5, 0.0);
    p.b_world += p.A_world * shift;
    p.aabb_min += shift;
    p.aabb_max += shift;
    changed[k] = true;
  }
  TopoMap reference = map;
  const ConnectivityStats full = update_connectivity(reference, 0.05);
  const ConnectivityStats partial = update_connectivity_of(map, 0.05, changed);
  ASSERT_EQ(map.edges.size(), reference.edges.size());
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    EXPECT_EQ(map.edges[e].i, reference.edges[e].i);
    EXPECT_EQ(map.edges[e].j, reference.edges[e].j);
    EXPECT_NEAR(map.edges[e].depth, reference.edges[e].depth, 1e-12);
  }
  EXPECT_LT(partial.box_pairs, full.box_pairs);

  // A pair of unchanged polytopes keeps what the map said of it, whatever it was: no LP looks at it.
  map.edges.front().depth = 123.0;
  update_connectivity_of(map, 0.05, std::vector<bool>(map.polytopes.size(), false));
  EXPECT_EQ(map.edges.front().depth, 123.0);
  EXPECT_THROW(update_connectivity_of(map, 0.05, std::vector<bool>(2, true)), std::invalid_argument);
}

TEST(UpdateConnectivity, RejectsNegativeDepth) {
  TopoMap map;
  EXPECT_THROW(update_connectivity(map, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace topomap::mapping
