#pragma once
/// \file
/// Makes a map polytope for a keyframe with polytope::generate, and turns the generator's input
/// indices into map-wide point references.

#include <string>
#include <vector>

#include "mapping/config/config.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// What a failed generation reports (the frame is skipped as a keyframe and counted).
struct PolytopeFailure {
  std::string reason;
};

/// Generates the free polytope around the sensor of keyframe `anchor`, in its lidar frame, from the raw
/// scan (`scan_local`, lidar frame, metres; so that the polytope is free of every measured point, not only
/// of the voxel representatives) plus the points of up to `config.neighbour_keyframes` previous keyframes.
/// The raw points the polytope references are appended to the anchor's points_local. Derived world
/// geometry is filled from the anchor's current pose. Returns false and fills `failure` when the
/// generator rejects the input (for example a point closer to the sensor than the robot radius).
bool make_polytope(TopoMap& map, KeyframeId anchor, const std::vector<Eigen::Vector3d>& scan_local,
                   const MappingConfig& config, MapPolytope& out, PolytopeFailure& failure);

/// Generates polytope `id` again in place from what the map keeps (its anchor's points_local and its
/// neighbour keyframes' points, under the current poses): the repair for a polytope drawn on several
/// keyframes that a deformation left with points inside. Returns false and fills `failure` when the
/// generator rejects the input; the polytope is then left as it was.
bool regenerate_polytope(TopoMap& map, PolytopeId id, const MappingConfig& config, PolytopeFailure& failure);

}  // namespace topomap::mapping
