// Queries: contains against brute force, shortest paths that stay inside the polytopes, the answers for
// unknown ids, outside points and disconnected pairs, and the JSON fields the issue names.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "mapping/geometry/connectivity.hpp"
#include "mapping/query/map_query.hpp"
#include "mapping/query/map_query_report.hpp"
#include "tests/support/synthetic_map.hpp"

namespace topomap::mapping {
namespace {

TopoMap grid_map(int columns, int rows) {
  SyntheticMapOptions options;
  options.columns = columns;
  options.rows = rows;
  options.ray_planes = 12;
  return make_synthetic_map(options);
}

/// Every segment of the path lies in the polytope the path names for it (sampled densely).
void expect_collision_free(const TopoMap& map, const FreePath& path) {
  ASSERT_TRUE(path.found) << path.reason;
  ASSERT_EQ(path.polytopes.size() + 1, path.waypoints.size());
  double length = 0.0;
  for (std::size_t k = 0; k < path.polytopes.size(); ++k) {
    const Eigen::Vector3d &a = path.waypoints[k], &b = path.waypoints[k + 1];
    length += (b - a).norm();
    for (int s = 0; s <= 20; ++s) {
      EXPECT_TRUE(map.polytopes[path.polytopes[k]].contains(a + (b - a) * (s / 20.0), 1e-9))
          << "segment " << k << " leaves polytope " << path.polytopes[k];
    }
  }
  EXPECT_NEAR(length, path.length_m, 1e-9);
}

TEST(MapQuery, ContainsMatchesBruteForce) {
  const TopoMap map = grid_map(5, 4);
  const MapIndex index(map);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> x(-10.0, 45.0), y(-10.0, 35.0), z(-2.0, 2.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d p(x(random), y(random), z(random));
    std::vector<PolytopeId> expected;
    for (const MapPolytope& polytope : map.polytopes) {
      if (polytope.contains(p, 1e-9)) expected.push_back(polytope.id);
    }
    EXPECT_EQ(index.containing(p), expected) << p.transpose();
  }
  EXPECT_TRUE(index.containing({1000.0, 0.0, 0.0}).empty());
}

TEST(MapQuery, PathAlongAChainStaysInside) {
  const TopoMap map = grid_map(5, 1);
  const MapIndex index(map);
  const FreePath path = index.path({0.0, 0.0, 0.0}, {32.0, 0.0, 0.5});
  expect_collision_free(map, path);
  EXPECT_EQ(path.polytopes, (std::vector<PolytopeId>{0, 1, 2, 3, 4}));
  EXPECT_GE(path.length_m, (Eigen::Vector3d(32.0, 0.0, 0.5)).norm() - 1e-9);
}

/// Shortest length from `from` to `to` over the same waypoint graph, by Bellman-Ford relaxation over
/// all (overlap, overlap) pairs that share a polytope: an independent check of the Dijkstra search.
double bellman_ford_length(const TopoMap& map, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const std::size_t n = map.edges.size();
  const double inf = std::numeric_limits<double>::infinity();
  auto shares = [&](const OverlapEdge& a, const OverlapEdge& b) {
    return a.i == b.i || a.i == b.j || a.j == b.i || a.j == b.j;
  };
  std::vector<double> d(n, inf);
  double best = inf;
  for (std::size_t e = 0; e < n; ++e) {
    const OverlapEdge& edge = map.edges[e];
    if (map.polytopes[edge.i].contains(from, 1e-9) || map.polytopes[edge.j].contains(from, 1e-9)) {
      d[e] = (edge.point_world - from).norm();
    }
  }
  for (const MapPolytope& p : map.polytopes) {
    if (p.contains(from, 1e-9) && p.contains(to, 1e-9)) best = (to - from).norm();
  }
  for (std::size_t round = 0; round < n; ++round)
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b)
        if (a != b && shares(map.edges[a], map.edges[b])) {
          d[b] = std::min(d[b], d[a] + (map.edges[a].point_world - map.edges[b].point_world).norm());
        }
  for (std::size_t e = 0; e < n; ++e) {
    const OverlapEdge& edge = map.edges[e];
    if (map.polytopes[edge.i].contains(to, 1e-9) || map.polytopes[edge.j].contains(to, 1e-9)) {
      best = std::min(best, d[e] + (to - edge.point_world).norm());
    }
  }
  return best;
}

TEST(MapQuery, PathIsTheShortestOverTheGraph) {
  const TopoMap map = grid_map(4, 3);
  const MapIndex index(map);
  std::mt19937 random(9);
  std::uniform_real_distribution<double> x(-4.0, 28.0), y(-4.0, 20.0), z(-1.0, 1.0);
  int found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector3d a(x(random), y(random), z(random)), b(x(random), y(random), z(random));
    const FreePath path = index.path(a, b);
    if (index.containing(a).empty() || index.containing(b).empty()) {
      EXPECT_FALSE(path.found);
      continue;
    }
    expect_collision_free(map, path);
    EXPECT_NEAR(path.length_m, bellman_ford_length(map, a, b), 1e-9);
    ++found;
  }
  EXPECT_GT(found, 20);
  // Start and goal in one polytope: a single straight segment.
  const FreePath inside = index.path({0.0, 0.0, 0.0}, {2.0, 1.0, 0.0});
  expect_collision_free(map, inside);
  EXPECT_EQ(inside.waypoints.size(), 2u);
}

TEST(MapQuery, ConnectedAndItsClearNegativeAnswers) {
  TopoMap map = grid_map(6, 1);
  for (std::size_t k = 3; k < 6; ++k) {  // move the last three 100 m away: two components
    MapPolytope& p = map.polytopes[k];
    const Eigen::Vector3d shift(0.0, 100.0, 0.0);
    p.b_world += p.A_world * shift;
    p.aabb_min += shift;
    p.aabb_max += shift;
    p.interior_world += shift;
    for (Eigen::Vector3d& v : p.vertices_world) v += shift;
  }
  update_connectivity(map, 0.01);
  const MapIndex index(map);
  EXPECT_EQ(index.components(), 2u);
  const FreePath joined = index.path_between(0, 2);
  expect_collision_free(map, joined);
  EXPECT_EQ(joined.polytopes, (std::vector<PolytopeId>{0, 1, 2}));
  EXPECT_FALSE(index.path_between(0, 4).found);

  const auto answer = [&](std::int64_t i, std::int64_t j) {
    return nlohmann::json::parse(report_connected(index, i, j, true));
  };
  EXPECT_TRUE(answer(0, 2)["connected"].get<bool>());
  EXPECT_EQ(answer(0, 2)["polytopes"], nlohmann::json::array({0, 1, 2}));
  EXPECT_FALSE(answer(1, 5)["connected"].get<bool>());
  EXPECT_TRUE(answer(1, 5)["known"].get<bool>());
  EXPECT_FALSE(answer(1, 17)["known"].get<bool>());
  EXPECT_FALSE(answer(-1, 2)["known"].get<bool>());
  EXPECT_NE(report_connected(index, 1, 17, false).find("polytope 17 is not in the map"), std::string::npos);
  EXPECT_NE(report_connected(index, 1, 5, false).find("are not connected"), std::string::npos);

  const nlohmann::json no_path =
      nlohmann::json::parse(report_path(index, {0, 0, 0}, {16.0, 100.0, 0.0}, true));
  EXPECT_FALSE(no_path["found"].get<bool>());
  EXPECT_TRUE(no_path["waypoints"].empty());
  EXPECT_NE(report_path(index, {0, 0, 0}, {0, 50, 0}, false).find("outside every polytope"),
            std::string::npos);
}

TEST(MapQuery, JsonAnswersHoldTheNamedFields) {
  const TopoMap map = grid_map(4, 1);
  const MapIndex index(map);
  const nlohmann::json info = nlohmann::json::parse(report_info(index, true));
  EXPECT_EQ(info["polytopes"], 4);
  EXPECT_EQ(info["keyframes"], 4);
  EXPECT_EQ(info["edges"], 3);
  EXPECT_EQ(info["connected_components"], 1);
  ASSERT_EQ(info["polytope_list"].size(), 4u);
  for (const auto& entry : info["polytope_list"]) {
    const auto id = entry["id"].get<std::size_t>();
    EXPECT_EQ(entry["keyframe"], map.polytopes[id].anchor);
    EXPECT_DOUBLE_EQ(entry["volume"].get<double>(), map.polytopes[id].volume_m3);
    const Eigen::Vector3d interior(entry["interior"][0], entry["interior"][1], entry["interior"][2]);
    EXPECT_TRUE(map.polytopes[id].contains(interior));
  }
  EXPECT_NEAR(info["total_volume_m3"].get<double>(), 4 * info["mean_volume_m3"].get<double>(), 1e-9);
  // Consecutive polytopes overlap (the path below runs through all four), so the union is smaller than
  // the sum, and at least the largest polytope.
  double largest = 0.0;
  for (const auto& p : map.polytopes) largest = std::max(largest, p.volume_m3);
  EXPECT_LT(info["union_volume_m3"].get<double>(), info["total_volume_m3"].get<double>() - 1e-6);
  EXPECT_GE(info["union_volume_m3"].get<double>(), largest - 1e-9);
  EXPECT_GE(info["overlapping_pairs"].get<int>(), 3);
  // Extent covers every polytope vertex; the trajectory length is the keyframe chain's.
  double length = 0.0;
  for (std::size_t k = 1; k < map.keyframes.size(); ++k)
    length += (map.keyframes[k].T_world_keyframe.translation() -
               map.keyframes[k - 1].T_world_keyframe.translation())
                  .norm();
  EXPECT_NEAR(info["trajectory_length_m"].get<double>(), length, 1e-9);
  for (const auto& p : map.polytopes) {
    for (const auto& v : p.vertices_world) {
      for (int a = 0; a < 3; ++a) {
        EXPECT_LE(info["extent_min"][a].get<double>(), v(a) + 1e-9);
        EXPECT_GE(info["extent_max"][a].get<double>(), v(a) - 1e-9);
      }
    }
  }
  EXPECT_TRUE(info["configuration"].is_object());

  const nlohmann::json contains = nlohmann::json::parse(report_contains(index, {4.0, 0.0, 0.0}, true));
  EXPECT_EQ(contains["polytopes"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(nlohmann::json::parse(report_contains(index, {4.0, 90.0, 0.0}, true))["polytopes"].size(), 0u);

  const nlohmann::json path = nlohmann::json::parse(report_path(index, {0, 0, 0}, {24, 0, 0}, true));
  ASSERT_TRUE(path["found"].get<bool>());
  EXPECT_EQ(path["polytopes"], nlohmann::json::array({0, 1, 2, 3}));
  ASSERT_EQ(path["waypoints"].size(), 5u);
  for (const auto& w : path["waypoints"]) EXPECT_EQ(w.size(), 3u);
}

}  // namespace
}  // namespace topomap::mapping
