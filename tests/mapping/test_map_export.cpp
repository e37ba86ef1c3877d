// Views and the geometry they draw: halfspace meshes, planes rebuilt under odometry poses, PLY and SVG
// contents checked against the map.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <functional>

#include <fstream>
#include <sstream>

#include "io/error.hpp"
#include "map_test_support.hpp"
#include "mapping/export/map_export.hpp"
#include "mapping/geometry/map_geometry_mesh.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/file_size_limit.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::mapping {
namespace {

Eigen::MatrixX3d box_normals() {
  Eigen::MatrixX3d A(6, 3);
  A << -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1;
  return A;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(HalfspaceMesh, BoxHasEightCornersSixOutwardFacesAndItsVolume) {
  Eigen::VectorXd b(6);
  b << 1, 3, 2, 2, 0.5, 1.5;  // [-1,3] x [-2,2] x [-0.5,1.5]
  const HalfspaceMesh mesh = mesh_of_halfspaces(box_normals(), b);
  ASSERT_TRUE(mesh.ok) << mesh.problem;
  EXPECT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.faces.size(), 6u);
  EXPECT_NEAR(mesh.volume, 4.0 * 4.0 * 2.0, 1e-9);
  EXPECT_NEAR(mesh.depth, 1.0, 1e-12);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();  // area normal of the face polygon
    const std::vector<int>& face = mesh.faces[f];
    for (std::size_t k = 0; k < face.size(); ++k) {
      newell += mesh.vertices[static_cast<std::size_t>(face[k])].cross(
          mesh.vertices[static_cast<std::size_t>(face[(k + 1) % face.size()])]);
    }
    EXPECT_GT(newell.normalized().dot(box_normals().row(mesh.face_plane[f]).transpose()), 0.999)
        << "face " << f;
  }
}

TEST(HalfspaceMesh, DuplicatedAndRedundantPlanesAddNoFaces) {
  Eigen::MatrixX3d A(8, 3);
  A << box_normals(), 1, 0, 0, 0.6, 0.8, 0;  // +x again, and a plane far outside
  Eigen::VectorXd b(8);
  b << 1, 1, 1, 1, 1, 1, 1, 10;
  const HalfspaceMesh mesh = mesh_of_halfspaces(A, b);
  ASSERT_TRUE(mesh.ok);
  EXPECT_EQ(mesh.faces.size(), 6u);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_NEAR(mesh.volume, 8.0, 1e-9);
}

TEST(HalfspaceMesh, EmptyOrUnboundedIsNotOk) {
  Eigen::VectorXd b(6);
  b << -2, 1, 1, 1, 1, 1;  // x >= 2 and x <= 1
  EXPECT_FALSE(mesh_of_halfspaces(box_normals(), b).ok);
  const Eigen::MatrixX3d A = box_normals().bottomRows(5);
  EXPECT_FALSE(mesh_of_halfspaces(A, Eigen::VectorXd::Ones(5)).ok);
}

TEST(MapGeometry, OdometryPosesMoveSingleKeyframePolytopesRigidly) {
  const TopoMap map = testing::small_map();
  for (const MapPolytope& p : map.polytopes) {
    const HalfspaceMesh odometry = polytope_mesh(map, p, PoseSet::odometry);
    ASSERT_TRUE(odometry.ok) << odometry.problem;
    EXPECT_NEAR(odometry.volume, p.volume_m3, 1e-6 * p.volume_m3);
    const Keyframe& kf = map.keyframes[p.anchor];
    const Eigen::Isometry3d move = kf.T_world_keyframe_odometry * kf.T_world_keyframe.inverse();
    for (const Eigen::Vector3d& v : p.vertices_world) {
      const Eigen::Vector3d moved = move * v;
      double nearest = 1e300;
      for (const Eigen::Vector3d& w : odometry.vertices) nearest = std::min(nearest, (w - moved).norm());
      EXPECT_LT(nearest, 1e-6) << "polytope " << p.id;
    }
  }
  EXPECT_TRUE(poses_differ(map));
}

TEST(MapGeometry, FacetPlanesFaceAwayFromTheQuery) {
  const TopoMap map = testing::small_map();
  const MapPolytope& p = map.polytopes[0];
  const WorldPlane facet = plane_world(map, p, p.planes[p.planes.size() - 2], PoseSet::optimised);
  EXPECT_NEAR(facet.normal.x(), 1.0, 1e-12);  // the triangle at x = 20, seen from the sensor at the origin
  EXPECT_NEAR(facet.offset, 20.0, 1e-12);
  const WorldPlane axis = plane_world(map, p, p.planes.back(), PoseSet::optimised);
  EXPECT_NEAR(axis.normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(axis.offset, 9.0, 1e-12);
}

TEST(MapExport, PlyHoldsEveryPolytopeAndTheTrajectory) {
  topomap::testing::TempDir dir;
  const TopoMap map = testing::small_map();
  const ExportStats stats = write_ply(map, dir.file("map.ply"), PoseSet::optimised);
  EXPECT_EQ(stats.polytopes_drawn, map.polytopes.size());
  std::istringstream in(read_text(dir.file("map.ply")));
  std::string line, word;
  std::size_t vertices = 0, faces = 0, edges = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream fields(line);
    fields >> word;
    if (word != "element") continue;
    fields >> word;
    (word == "vertex" ? vertices
     : word == "face" ? faces
                      : edges) = [&] {
      std::size_t n;
      fields >> n;
      return n;
    }();
  }
  std::size_t expected_vertices = map.keyframes.size();
  for (const MapPolytope& p : map.polytopes)
    expected_vertices += mesh_of_halfspaces(p.A_world, p.b_world).vertices.size();
  EXPECT_EQ(vertices, expected_vertices);
  EXPECT_EQ(edges, map.keyframes.size() - 1);
  std::vector<Eigen::Vector3d> positions;
  for (std::size_t k = 0; k < vertices; ++k) {
    Eigen::Vector3d p;
    int r, g, b;
    in >> p.x() >> p.y() >> p.z() >> r >> g >> b;
    positions.push_back(p);
  }
  for (std::size_t k = 0; k < map.keyframes.size(); ++k) {
    EXPECT_LT(
        (positions[vertices - map.keyframes.size() + k] - map.keyframes[k].T_world_keyframe.translation())
            .norm(),
        1e-5);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    std::size_t n, a, b, c;
    in >> n >> a >> b >> c;
    ASSERT_EQ(n, 3u);
    EXPECT_LT(std::max({a, b, c}), vertices - map.keyframes.size());  // faces use polytope vertices only
  }
  EXPECT_TRUE(static_cast<bool>(in));
}

TEST(MapExport, SvgDrawsBeforeAndAfterWhenPosesDiffer) {
  topomap::testing::TempDir dir;
  const TopoMap drifted = testing::small_map();
  const ExportStats both = write_svg(drifted, dir.file("both.svg"));
  EXPECT_TRUE(both.side_by_side);
  const std::string svg = read_text(dir.file("both.svg"));
  EXPECT_EQ(count(svg, "<polygon"), 2 * drifted.polytopes.size());
  EXPECT_EQ(count(svg, "before: odometry poses"), 1u);
  EXPECT_EQ(count(svg, "after: optimised poses"), 1u);
  // A trajectory in each of the two map panels, and both again in the overlay panel (no ground truth).
  EXPECT_EQ(count(svg, "<polyline"), 4u);

  TopoMap corrected = drifted;
  for (Keyframe& kf : corrected.keyframes) kf.T_world_keyframe_odometry = kf.T_world_keyframe;
  const ExportStats one = write_svg(corrected, dir.file("one.svg"));
  EXPECT_FALSE(one.side_by_side);
  EXPECT_EQ(count(read_text(dir.file("one.svg")), "<polygon"), corrected.polytopes.size());
  EXPECT_THROW(write_svg(corrected, dir.file("no/such/folder.svg")), io::IoError);
}

TEST(MapExport, PolytopesThatCannotBeRebuiltAreCountedNotDrawn) {
  topomap::testing::TempDir dir;
  TopoMap map = testing::small_map();
  map.polytopes[1].planes[0].kind = PlaneRef::Kind::ray;  // a ray through keyframe 1's point 0 ...
  map.polytopes[1].planes[0].offset_ref = {1, 0};
  map.keyframes[1].points_local[0] = Eigen::Vector3d::Zero();  // ... which is at the query: degenerate
  const ExportStats stats = write_ply(map, dir.file("map.ply"), PoseSet::odometry);
  EXPECT_EQ(stats.polytopes_skipped, 1u);
  ASSERT_EQ(stats.skipped.size(), 1u);
  EXPECT_NE(stats.skipped[0].find("polytope 1"), std::string::npos) << stats.skipped[0];
}

using ::topomap::testing::FileSizeLimit;

TEST(MapExport, AFailedWriteLeavesThePreviousViewByteIdentical) {
  topomap::testing::TempDir dir;
  const TopoMap map = testing::small_map();
  const std::string previous = "the previous, good view\n";
  const std::vector<std::pair<std::string, std::function<void(const std::string&)>>> writers = {
      {"map.ply", [&](const std::string& path) { write_ply(map, path); }},
      {"map.svg", [&](const std::string& path) { write_svg(map, path); }}};
  for (const auto& writer : writers) {  // no structured binding: clang 14 cannot capture one in a lambda
    const auto& write = writer.second;
    const std::string path = dir.write(writer.first, previous);
    std::string message;
    {
      const FileSizeLimit limit(512);  // both views of the small map are larger
      message = topomap::testing::error_of<io::IoError>([&] { write(path); });
    }
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_EQ(read_text(path), previous);
  }
  EXPECT_EQ(
      std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()),
      2)
      << "no temporary file is left";
  write_svg(map, dir.file("map.svg"));  // without the limit the same call succeeds
  ExportStats stats;
  EXPECT_EQ(read_text(dir.file("map.svg")), svg_document(map, stats));
}

}  // namespace
}  // namespace topomap::mapping
