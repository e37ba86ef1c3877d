#pragma once
/// \file
/// The deformable topological map: keyframes, polytopes anchored to them, and the free-space
/// connectivity between polytopes. What is stored is references; geometry is derived (see reproject()).

#include <string>
#include <vector>

#include "mapping/model/keyframe.hpp"
#include "mapping/model/map_polytope.hpp"

namespace topomap::mapping {

/// Polytopes i and j overlap with positive depth; `point_world` is a deepest point of the overlap.
struct OverlapEdge {
  PolytopeId i = 0, j = 0;
  double depth = 0.0;  ///< metres: radius of the largest ball in both polytopes centred at point_world
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
};

class TopoMap {
 public:
  std::vector<Keyframe> keyframes;     ///< indexed by KeyframeId (id == position)
  std::vector<MapPolytope> polytopes;  ///< indexed by PolytopeId (id == position)
  std::vector<OverlapEdge> edges;
  std::string source;              ///< the sequence it was built from
  std::string configuration_yaml;  ///< the configuration used, as YAML text

  /// World position of a reference under the current keyframe poses.
  Eigen::Vector3d position(const MapPolytope& polytope, const PointRef& ref) const;
};

}  // namespace topomap::mapping
