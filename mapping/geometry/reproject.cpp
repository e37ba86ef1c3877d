#include "mapping/geometry/reproject.hpp"

#include <stdexcept>

#include "mapping/geometry/map_geometry.hpp"

namespace topomap::mapping {

namespace {
constexpr double kInsideTolerance = 1e-9;  // metres, as polytope/'s point-free guarantee

std::size_t count_points_inside(const TopoMap& map, const MapPolytope& polytope) {
  std::size_t inside = 0;
  for (KeyframeId id : polytope.source_keyframes) {
    const Keyframe& kf = map.keyframes.at(id);
    for (const auto& p_local : kf.points_local) {
      const Eigen::Vector3d p = kf.T_world_keyframe * p_local;
      if (((polytope.A_world * p - polytope.b_world).array() < -kInsideTolerance).all()) ++inside;
    }
  }
  return inside;
}
}  // namespace

ReprojectStats reproject(TopoMap& map, const io::Poses& T_world_keyframe) {
  if (T_world_keyframe.size() != map.keyframes.size()) {
    throw std::invalid_argument("reproject: " + std::to_string(T_world_keyframe.size()) + " poses for " +
                                std::to_string(map.keyframes.size()) + " keyframes");
  }
  for (std::size_t k = 0; k < map.keyframes.size(); ++k)
    map.keyframes[k].T_world_keyframe = T_world_keyframe[k];
  ReprojectStats stats;
  for (auto& polytope : map.polytopes) {
    rebuild_polytope(map, polytope, PoseSet::optimised);
    ++stats.polytopes;
    if (polytope.source_keyframes.size() > 1) {
      const std::size_t inside = count_points_inside(map, polytope);
      stats.points_inside += inside;
      if (inside > 0) {
        ++stats.polytopes_violated;
        stats.violated.push_back(polytope.id);
      }
    }
  }
  return stats;
}

}  // namespace topomap::mapping
