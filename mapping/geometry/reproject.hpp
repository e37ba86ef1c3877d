#pragma once
/// \file
/// Deforming the whole map to a new set of keyframe poses (after a pose-graph solve).

#include <vector>

#include "io/kitti_files.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

struct ReprojectStats {
  std::size_t polytopes = 0;
  /// Polytopes drawing on several keyframes whose points were found strictly inside after the move
  /// (their keyframes moved relative to each other), and those points. Zero when polytopes draw on their
  /// anchor keyframe only: such a polytope moves rigidly with its keyframe and stays free.
  std::size_t polytopes_violated = 0, points_inside = 0;
  std::vector<PolytopeId> violated;  ///< to repair (polytope_factory.hpp: regenerate_polytope)
};

/// Sets keyframe k's pose to T_world_keyframe[k], rebuilds every polytope (halfspaces, vertices, volume)
/// from its point references (map_geometry.hpp), and re-checks polytopes that draw on several
/// keyframes against those keyframes' points. Edges are not updated (see connectivity.hpp).
ReprojectStats reproject(TopoMap& map, const io::Poses& T_world_keyframe);

}  // namespace topomap::mapping
