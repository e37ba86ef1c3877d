#include "polytope/redundancy.hpp"

#include "polytope/halfspace_intersection_internal.hpp"

namespace topomap::polytope {

bool remove_redundant(const Planes& planes, const Eigen::Vector3d& centre, ConvexHull3& hull, Planes& kept,
                      std::vector<Eigen::Vector3d>& vertices, std::vector<std::vector<int>>& faces,
                      CheckScope scope) {
  thread_local HalfspaceIntersection result;  // its buffers are reused from call to call
  kept.clear();
  vertices.clear();
  if (!intersect_halfspaces(planes, centre, hull, result, scope)) return false;
  kept.reserve(result.face_plane.size());
  for (int i : result.face_plane) kept.push_back(planes[static_cast<std::size_t>(i)]);
  vertices = result.vertices;
  faces.resize(result.faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    faces[f].assign(result.faces[f].begin(), result.faces[f].end());
  return kept.size() >= 4;
}

}  // namespace topomap::polytope
