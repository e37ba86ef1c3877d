#pragma once
/// \file
/// Deforming the whole map to a new set of keyframe poses (after a pose-graph solve).

#include <string>
#include <vector>

#include "io/kitti_files.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

struct ReprojectStats {
  std::size_t polytopes = 0;
  /// Polytopes whose keyframes all moved by one rigid motion (within 1e-10 m over the polytope's box),
  /// so their halfspaces and vertices were moved by it, and those rebuilt from their point references.
  std::size_t polytopes_moved_rigidly = 0, polytopes_rebuilt = 0;
  /// Polytopes drawing on several keyframes whose points were found strictly inside after the move
  /// (their keyframes moved relative to each other), and those points. Zero when polytopes draw on their
  /// anchor keyframe only: such a polytope moves rigidly with its keyframe and stays free.
  std::size_t polytopes_violated = 0, points_inside = 0;
  std::vector<PolytopeId> violated;  ///< to repair (polytope_factory.hpp: regenerate_polytope)
  /// Polytopes whose planes, rebuilt from their points, bound no region under the new poses (also counted
  /// in polytopes_violated and listed in violated), with the rebuild's error per polytope. Each keeps its
  /// previous geometry moved with its anchor keyframe until it is regenerated.
  std::size_t polytopes_unbuilt = 0;
  std::vector<std::string> unbuilt_reasons;
  /// Per polytope (indexed as map.polytopes): a bound on how far any point of its bounding box moved, m
  /// (the largest over the keyframes it draws on of |R - I|_F |x|max + |t|, D = (R, t) the keyframe's
  /// world-frame move). 0 exactly when none of its keyframes moved.
  std::vector<double> displacement_m;
};

/// Sets keyframe k's pose to T_world_keyframe[k] and brings every polytope's derived geometry
/// (halfspaces, vertices, interior point, volume) to the new poses. A polytope whose keyframes all moved
/// by the same rigid motion D (the usual case: a polytope draws on its anchor keyframe only) is moved by
/// D, which is exact and costs O(planes + vertices); the others are rebuilt from their point references
/// (map_geometry.hpp) and re-checked against their keyframes' points. Requires what every map of this
/// library satisfies: the derived geometry matches the keyframes' current T_world_keyframe (the factory,
/// the map file reader and reproject itself leave it so). Edges are not updated (see connectivity.hpp).
ReprojectStats reproject(TopoMap& map, const io::Poses& T_world_keyframe);

}  // namespace topomap::mapping
