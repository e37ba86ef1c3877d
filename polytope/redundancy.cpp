#include "polytope/redundancy.hpp"

#include "polytope/halfspace_intersection_internal.hpp"

namespace topomap::polytope {

bool remove_redundant(const Planes& planes, const Eigen::Vector3d& centre, ConvexHull3& hull,
                      ReducedPolytope& out, CheckScope scope, std::string* why) {
  thread_local HalfspaceIntersection result;  // its buffers are reused from call to call
  out.kept.clear();
  out.vertices.clear();
  out.volume_m3 = 0.0;
  if (!intersect_halfspaces(planes, centre, hull, result, scope)) {
    if (why) *why = result.problem;
    return false;
  }
  out.kept.reserve(result.face_plane.size());
  for (int i : result.face_plane) out.kept.push_back(planes[static_cast<std::size_t>(i)]);
  out.vertices = result.vertices;
  out.faces.resize(result.faces.size());
  for (std::size_t f = 0; f < out.faces.size(); ++f)
    out.faces[f].assign(result.faces[f].begin(), result.faces[f].end());
  out.volume_m3 = result.volume_m3;
  if (out.kept.size() >= 4) return true;
  if (why) *why = std::to_string(out.kept.size()) + " faces, fewer than four";
  return false;
}

}  // namespace topomap::polytope
