#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

Eigen::Vector3d TopoMap::position(const MapPolytope& polytope, const PointRef& ref) const {
  if (ref.is_box()) {
    return keyframes.at(polytope.anchor).T_world_keyframe * polytope.box_points_local.at(ref.index);
  }
  const Keyframe& kf = keyframes.at(ref.keyframe);
  return kf.T_world_keyframe * kf.points_local.at(ref.index);
}

}  // namespace topomap::mapping
