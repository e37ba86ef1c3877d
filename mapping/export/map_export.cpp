#include "mapping/export/map_export.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/atomic_file.hpp"
#include "mapping/export/map_export_colour.hpp"

namespace topomap::mapping {

HalfspaceMesh polytope_mesh(const TopoMap& map, const MapPolytope& polytope, PoseSet poses) {
  if (poses == PoseSet::optimised) return mesh_of_halfspaces(polytope.A_world, polytope.b_world);
  Eigen::MatrixX3d A;
  Eigen::VectorXd b;
  try {
    halfspaces_world(map, polytope, poses, A, b);
  } catch (const std::exception& e) {
    HalfspaceMesh failed;
    failed.problem = e.what();
    return failed;
  }
  return mesh_of_halfspaces(A, b);
}

namespace {

void put_vertex(std::ostream& out, const Eigen::Vector3d& p, const Rgb& c) {
  char line[160];
  std::snprintf(line, sizeof line, "%.6f %.6f %.6f %d %d %d\n", p.x(), p.y(), p.z(), c.r, c.g, c.b);
  out << line;
}

}  // namespace

std::string ply_document(const TopoMap& map, PoseSet poses, ExportStats& stats) {
  std::ostringstream vertices, faces;
  std::size_t vertex_count = 0, face_count = 0;
  for (const MapPolytope& polytope : map.polytopes) {
    const HalfspaceMesh mesh = polytope_mesh(map, polytope, poses);
    if (!mesh.ok) {
      ++stats.polytopes_skipped;
      stats.skipped.push_back("polytope " + std::to_string(polytope.id) + ": " + mesh.problem);
      continue;
    }
    ++stats.polytopes_drawn;
    const Rgb colour = polytope_colour(polytope.id);
    for (const Eigen::Vector3d& v : mesh.vertices) put_vertex(vertices, v, colour);
    for (const std::vector<int>& face : mesh.faces) {
      for (std::size_t t = 1; t + 1 < face.size(); ++t) {  // fans: CloudCompare reads triangles only
        faces << "3 " << vertex_count + static_cast<std::size_t>(face[0]) << ' '
              << vertex_count + static_cast<std::size_t>(face[t]) << ' '
              << vertex_count + static_cast<std::size_t>(face[t + 1]) << '\n';
        ++face_count;
      }
    }
    vertex_count += mesh.vertices.size();
  }
  const std::size_t trajectory_first = vertex_count;
  for (const Keyframe& kf : map.keyframes)
    put_vertex(vertices, keyframe_pose(kf, poses).translation(), kTrajectory);
  vertex_count += map.keyframes.size();
  const std::size_t edge_count = map.keyframes.empty() ? 0 : map.keyframes.size() - 1;

  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment topomap map: polytopes (one colour each) and keyframe trajectory, "
      << (poses == PoseSet::odometry ? "odometry" : "optimised") << " poses, world frame, metres\n"
      << "element vertex " << vertex_count
      << "\nproperty double x\nproperty double y\nproperty double z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "element face " << face_count << "\nproperty list uchar int vertex_indices\n"
      << "element edge " << edge_count << "\nproperty int vertex1\nproperty int vertex2\nend_header\n"
      << vertices.str() << faces.str();
  for (std::size_t k = 0; k < edge_count; ++k)
    out << trajectory_first + k << ' ' << trajectory_first + k + 1 << '\n';
  return out.str();
}

ExportStats write_ply(const TopoMap& map, const std::string& path, PoseSet poses) {
  ExportStats stats;
  io::write_file_atomically(path, ply_document(map, poses, stats));
  return stats;
}

}  // namespace topomap::mapping
