// The JSON for planners (mapping/query/map_json.hpp): the export read back with a JSON library against the
// binary map it came from, the polytope answer under both pose sets, and the path answer's corridor.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <nlohmann/json.hpp>

#include "mapping/mapfile/map_file.hpp"
#include "mapping/query/map_json.hpp"
#include "mapping/query/map_query.hpp"
#include "mapping/query/map_query_report.hpp"
#include "tests/mapping/map_test_support.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::mapping {
namespace {

constexpr double kTolerance = 1e-9;  ///< metres: JSON geometry against the map's derived geometry

Eigen::Vector3d vec(const nlohmann::json& j) {
  EXPECT_EQ(j.size(), 3u);
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

/// n.x <= b + kTolerance for every halfspace of a JSON polytope object, and the depth of x in it.
double depth_in(const nlohmann::json& polytope, const Eigen::Vector3d& x) {
  const nlohmann::json& h = polytope.at("halfspaces");
  double depth = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < h.at("offsets").size(); ++k)
    depth = std::min(depth, h["offsets"][k].get<double>() - vec(h["normals"][k]).dot(x));
  return depth;
}

/// The polytope object against the map's polytope (A, b given: stored or rebuilt under some poses).
void expect_polytope_matches(const nlohmann::json& j, const MapPolytope& p, const Eigen::MatrixX3d& A,
                             const Eigen::VectorXd& b, const std::vector<PolytopeId>& neighbours) {
  SCOPED_TRACE("polytope " + std::to_string(p.id));
  EXPECT_EQ(j.at("id").get<PolytopeId>(), p.id);
  EXPECT_EQ(j.at("anchor_keyframe").get<KeyframeId>(), p.anchor);
  const nlohmann::json& h = j.at("halfspaces");
  ASSERT_EQ(h.at("normals").size(), static_cast<std::size_t>(A.rows()));
  ASSERT_EQ(h.at("offsets").size(), static_cast<std::size_t>(b.size()));
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    const Eigen::Vector3d n = vec(h["normals"][static_cast<std::size_t>(k)]);
    EXPECT_LE((n - A.row(k).transpose()).norm(), kTolerance) << "normal " << k;
    EXPECT_NEAR(n.norm(), 1.0, 1e-12) << "normal " << k << " is a unit vector";
    EXPECT_NEAR(h["offsets"][static_cast<std::size_t>(k)].get<double>(), b(k), kTolerance) << "offset " << k;
  }
  const nlohmann::json& vertices = j.at("vertices");
  for (const auto& v : vertices) EXPECT_GE(depth_in(j, vec(v)), -kTolerance) << "a vertex is outside";
  // Every face lies on its halfspace's plane, and faces use every vertex.
  ASSERT_EQ(j.at("faces").size(), j.at("face_halfspaces").size());
  std::vector<int> used(vertices.size(), 0);
  for (std::size_t f = 0; f < j["faces"].size(); ++f) {
    const auto row = j["face_halfspaces"][f].get<std::size_t>();
    ASSERT_LT(row, h["offsets"].size());
    EXPECT_GE(j["faces"][f].size(), 3u);
    for (const auto& index : j["faces"][f]) {
      const auto v = index.get<std::size_t>();
      ASSERT_LT(v, vertices.size());
      used[v] = 1;
      EXPECT_NEAR(vec(h["normals"][row]).dot(vec(vertices[v])), h["offsets"][row].get<double>(), 1e-7)
          << "face " << f << " vertex " << v;
    }
  }
  for (std::size_t v = 0; v < used.size(); ++v) EXPECT_TRUE(used[v]) << "vertex " << v << " on no face";
  EXPECT_EQ(j.at("neighbours").get<std::vector<PolytopeId>>(), neighbours);
  const Eigen::Vector3d interior = vec(j.at("interior"));
  EXPECT_NEAR(depth_in(j, interior), j.at("depth_m").get<double>(), 1e-7);
  EXPECT_GT(j.at("volume_m3").get<double>(), 0.0);
}

std::vector<PolytopeId> neighbours_of(const TopoMap& map, PolytopeId id) {
  std::vector<PolytopeId> out;
  for (const OverlapEdge& e : map.edges) {
    if (e.i == id) out.push_back(e.j);
    if (e.j == id) out.push_back(e.i);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(MapJson, ExportReadBackMatchesTheBinaryMap) {
  const topomap::testing::TempDir dir;
  save_map(dir.file("m.topomap"), testing::small_map());
  const TopoMap map = load_map(dir.file("m.topomap"));
  const nlohmann::json doc = nlohmann::json::parse(map_document(map));
  EXPECT_EQ(doc.at("schema"), kJsonSchemaName);
  EXPECT_EQ(doc.at("schema_version"), kJsonSchemaVersion);
  EXPECT_EQ(doc.at("document"), "map");
  EXPECT_EQ(doc.at("source"), map.source);

  ASSERT_EQ(doc.at("polytopes").size(), map.polytopes.size());
  for (const MapPolytope& p : map.polytopes) {
    const nlohmann::json& j = doc["polytopes"][p.id];
    expect_polytope_matches(j, p, p.A_world, p.b_world, neighbours_of(map, p.id));
    ASSERT_EQ(j["vertices"].size(), p.vertices_world.size());
    for (std::size_t v = 0; v < p.vertices_world.size(); ++v)
      EXPECT_LE((vec(j["vertices"][v]) - p.vertices_world[v]).norm(), kTolerance) << p.id << " vertex " << v;
    EXPECT_LE((vec(j["interior"]) - p.interior_world).norm(), kTolerance);
    EXPECT_NEAR(j["depth_m"].get<double>(), p.interior_depth, kTolerance);
    EXPECT_NEAR(j["volume_m3"].get<double>(), p.volume_m3, 1e-9 * p.volume_m3);
    EXPECT_LE((vec(j["aabb_min"]) - p.aabb_min).norm(), kTolerance);
    EXPECT_LE((vec(j["aabb_max"]) - p.aabb_max).norm(), kTolerance);
  }
  EXPECT_EQ(doc["polytopes"][0]["halfspaces"]["offsets"].size(), map.polytopes[0].planes.size())
      << "the redundant facet and axis planes of polytope 0 are there too";

  ASSERT_FALSE(map.edges.empty());
  ASSERT_EQ(doc.at("edges").size(), map.edges.size());
  for (std::size_t e = 0; e < map.edges.size(); ++e) {
    const nlohmann::json& edge = doc["edges"][e];
    EXPECT_EQ(edge.at("i").get<PolytopeId>(), map.edges[e].i);
    EXPECT_EQ(edge.at("j").get<PolytopeId>(), map.edges[e].j);
    const Eigen::Vector3d x = vec(edge.at("point"));
    EXPECT_LE((x - map.edges[e].point_world).norm(), kTolerance);
    EXPECT_NEAR(edge.at("depth_m").get<double>(), map.edges[e].depth, kTolerance);
    // The overlap point, read back, is inside both polytopes as the JSON describes them.
    EXPECT_GT(depth_in(doc["polytopes"][map.edges[e].i], x), 0.0) << "edge " << e;
    EXPECT_GT(depth_in(doc["polytopes"][map.edges[e].j], x), 0.0) << "edge " << e;
  }

  ASSERT_EQ(doc.at("keyframes").size(), map.keyframes.size());
  bool differ = false;
  for (const Keyframe& k : map.keyframes) {
    const nlohmann::json& j = doc["keyframes"][k.id];
    EXPECT_EQ(j.at("frame_index").get<std::size_t>(), k.frame_index);
    EXPECT_EQ(j.at("time_s").get<double>(), k.time);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(j.at("T_world_keyframe_optimised")[r][c].get<double>(), k.T_world_keyframe(r, c));
        EXPECT_EQ(j.at("T_world_keyframe_odometry")[r][c].get<double>(), k.T_world_keyframe_odometry(r, c));
        differ = differ || k.T_world_keyframe(r, c) != k.T_world_keyframe_odometry(r, c);
      }
  }
  EXPECT_TRUE(differ) << "the test map has odometry drift: both pose sets must be told apart";
}

TEST(MapJson, PolytopeUnderEachPoseSetAndUnknownIds) {
  const TopoMap map = testing::small_map();
  for (const PolytopeId id : {PolytopeId{0}, PolytopeId{4}}) {
    const nlohmann::json opt = nlohmann::json::parse(polytope_document(map, id, PoseSet::optimised));
    EXPECT_EQ(opt.at("schema_version"), kJsonSchemaVersion);
    EXPECT_EQ(opt.at("document"), "polytope");
    EXPECT_EQ(opt.at("poses"), "optimised");
    expect_polytope_matches(opt.at("polytope"), map.polytopes[id], map.polytopes[id].A_world,
                            map.polytopes[id].b_world, neighbours_of(map, id));
    Eigen::MatrixX3d A;
    Eigen::VectorXd b;
    halfspaces_world(map, map.polytopes[id], PoseSet::odometry, A, b);
    const nlohmann::json odo = nlohmann::json::parse(polytope_document(map, id, PoseSet::odometry));
    EXPECT_EQ(odo.at("poses"), "odometry");
    expect_polytope_matches(odo.at("polytope"), map.polytopes[id], A, b, neighbours_of(map, id));
    if (id > 0) {  // keyframe 0 has no drift yet; later ones do, so their polytopes move
      EXPECT_GT((vec(odo["polytope"]["interior"]) - vec(opt["polytope"]["interior"])).norm(), 0.01);
    }
  }
  EXPECT_THROW(polytope_document(map, 6, PoseSet::optimised), std::out_of_range);
  try {
    polytope_text(map, 99, PoseSet::optimised);
    ADD_FAILURE() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("ids 0..5"), std::string::npos) << e.what();
  }
  const std::string text = polytope_text(map, 1, PoseSet::optimised);
  EXPECT_NE(text.find("anchor keyframe 1"), std::string::npos) << text;
  EXPECT_NE(text.find("halfspaces"), std::string::npos) << text;
  EXPECT_EQ(parse_pose_set("optimized", "--poses"), PoseSet::optimised);
  EXPECT_EQ(parse_pose_set("odometry", "--poses"), PoseSet::odometry);
  EXPECT_THROW(parse_pose_set("truth", "--poses"), std::invalid_argument);
}

TEST(MapJson, APolytopeThatCannotBeRebuiltUnderTheOdometryPosesIsAnErrorNamingIt) {
  TopoMap map = testing::small_map();
  // A facet plane on points of keyframes 1, 2 and 3 that are collinear under the odometry poses only
  // (world (2, 20, 0), (3, 20, 1), (4, 20, 2)); under the optimised poses they make a triangle.
  const std::array<KeyframeId, 3> keyframes = {1, 2, 3};
  PlaneRef facet;
  facet.kind = PlaneRef::Kind::facet;
  for (std::size_t k = 0; k < 3; ++k) {
    Keyframe& kf = map.keyframes[keyframes[k]];
    const Eigen::Vector3d world(2.0 + static_cast<double>(k), 20.0, static_cast<double>(k));
    kf.points_local.push_back(kf.T_world_keyframe_odometry.inverse() * world);
    facet.normal_refs[k] = PointRef{kf.id, static_cast<std::uint32_t>(kf.points_local.size() - 1)};
  }
  facet.offset_ref = facet.normal_refs[0];
  MapPolytope& p = map.polytopes[1];
  p.planes.push_back(facet);
  rebuild_polytope(map, p, PoseSet::optimised);
  ASSERT_EQ(p.A_world.rows(), static_cast<Eigen::Index>(p.planes.size()));
  const nlohmann::json optimised = nlohmann::json::parse(polytope_document(map, 1, PoseSet::optimised));
  EXPECT_EQ(optimised["polytope"]["halfspaces"]["offsets"].size(), p.planes.size());
  try {
    polytope_document(map, 1, PoseSet::odometry);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("polytope 1 under the odometry poses"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("degenerate facet"), std::string::npos) << e.what();
  }
}

TEST(MapJson, PathCarriesTheCorridorAndOverlapPointsInsideBothPolytopes) {
  const TopoMap map = testing::small_map();
  const MapIndex index(map);
  // From the first keyframe's box to the last one's (3 x 2 serpentine, 8 m apart).
  const nlohmann::json path = nlohmann::json::parse(report_path(index, {0, 0, 0}, {0, 8, 0.5}, true));
  EXPECT_EQ(path.at("schema_version"), kJsonSchemaVersion);
  EXPECT_EQ(path.at("document"), "path");
  ASSERT_TRUE(path.at("found").get<bool>()) << path.dump();
  const auto ids = path.at("polytopes").get<std::vector<PolytopeId>>();
  ASSERT_GE(ids.size(), 2u);
  ASSERT_EQ(path.at("corridor").size(), ids.size());
  ASSERT_EQ(path.at("overlaps").size(), ids.size() - 1);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const MapPolytope& p = map.polytopes[ids[k]];
    expect_polytope_matches(path["corridor"][k], p, p.A_world, p.b_world, neighbours_of(map, p.id));
    // The segment's ends are inside its polytope as the corridor describes it.
    EXPECT_GE(depth_in(path["corridor"][k], vec(path["waypoints"][k])), -kTolerance);
    EXPECT_GE(depth_in(path["corridor"][k], vec(path["waypoints"][k + 1])), -kTolerance);
  }
  for (std::size_t k = 0; k + 1 < ids.size(); ++k) {
    const nlohmann::json& o = path["overlaps"][k];
    EXPECT_EQ(o.at("polytopes"), nlohmann::json::array({ids[k], ids[k + 1]}));
    const Eigen::Vector3d x = vec(o.at("point"));
    const double a = depth_in(path["corridor"][k], x), b = depth_in(path["corridor"][k + 1], x);
    EXPECT_GT(a, 0.0) << "overlap " << k << " outside polytope " << ids[k];
    EXPECT_GT(b, 0.0) << "overlap " << k << " outside polytope " << ids[k + 1];
    EXPECT_NEAR(o.at("depth_m").get<double>(), std::min(a, b), 1e-9);
  }
  // No path: the corridor and overlaps are there, empty.
  const nlohmann::json none = nlohmann::json::parse(report_path(index, {0, 0, 0}, {500, 0, 0}, true));
  EXPECT_FALSE(none["found"].get<bool>());
  EXPECT_TRUE(none.at("corridor").empty());
  EXPECT_TRUE(none.at("overlaps").empty());
}

}  // namespace
}  // namespace topomap::mapping
