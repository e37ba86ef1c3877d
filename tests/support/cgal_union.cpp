#include "tests/support/cgal_union.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "mapping/geometry/map_geometry_mesh.hpp"

namespace topomap::testing {

namespace {
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;

ExactMesh exact_mesh_of(const mapping::MapPolytope& p) {
  const mapping::HalfspaceMesh m = mapping::mesh_of_halfspaces(p.A_world, p.b_world);
  if (!m.ok) throw std::runtime_error("polytope " + std::to_string(p.id) + ": no mesh (" + m.problem + ")");
  ExactMesh mesh;
  std::vector<ExactMesh::Vertex_index> vertex;
  for (const Eigen::Vector3d& v : m.vertices) vertex.push_back(mesh.add_vertex({v.x(), v.y(), v.z()}));
  for (const std::vector<int>& f : m.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      mesh.add_face(vertex[static_cast<std::size_t>(f[0])], vertex[static_cast<std::size_t>(f[k])],
                    vertex[static_cast<std::size_t>(f[k + 1])]);
  return mesh;
}
}  // namespace

double cgal_union_volume_m3(const std::vector<mapping::MapPolytope>& polytopes) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  ExactMesh so_far;
  for (const mapping::MapPolytope& p : polytopes) {
    ExactMesh mesh = exact_mesh_of(p);
    if (so_far.is_empty()) {
      so_far = std::move(mesh);
      continue;
    }
    ExactMesh joined;
    if (!PMP::corefine_and_compute_union(so_far, mesh, joined))
      throw std::runtime_error("polytope " + std::to_string(p.id) + ": CGAL's corefinement union failed");
    so_far = std::move(joined);
  }
  return CGAL::to_double(PMP::volume(so_far));
}

}  // namespace topomap::testing
