#pragma once
/// \file
/// Views of a map a person can open: a coloured PLY mesh of the polytopes with the keyframe trajectory
/// (MeshLab, CloudCompare), and an SVG top view of trajectory and polytope footprints, before and after
/// deformation side by side when the odometry and optimised poses differ.

#include <cstddef>
#include <string>
#include <vector>

#include "mapping/geometry/map_geometry.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

struct ExportStats {
  std::size_t polytopes_drawn = 0;
  std::size_t polytopes_skipped = 0;  ///< could not be rebuilt under the chosen poses
  std::vector<std::string> skipped;   ///< why, one line per skipped polytope
  bool side_by_side = false;          ///< SVG: before and after deformation were both drawn
};

/// An ASCII PLY: per polytope its triangulated faces in one colour, then the keyframe positions as
/// vertices joined by edges (element "edge"), all placed by `poses`. What was drawn goes into `stats`.
std::string ply_document(const TopoMap& map, PoseSet poses, ExportStats& stats);

/// An SVG top view (x right, y up, metres with a scale bar): footprints (the convex hull of each
/// polytope's vertices projected on z = 0), the trajectory and its keyframes. When some keyframe's
/// odometry pose differs from its optimised pose, two panels share one scale: the map placed by the
/// odometry poses (polytopes rebuilt from their references) and the optimised map.
std::string svg_document(const TopoMap& map, ExportStats& stats);

/// ply_document written atomically (io::write_file_atomically): a failed write throws io::IoError naming
/// the file and leaves a previous file at `path` byte-identical.
ExportStats write_ply(const TopoMap& map, const std::string& path, PoseSet poses = PoseSet::optimised);

/// svg_document written atomically, as write_ply.
ExportStats write_svg(const TopoMap& map, const std::string& path);

/// One polytope's geometry under `poses`: the stored halfspaces for PoseSet::optimised, planes rebuilt
/// from the references otherwise. Not ok (with the reason) when the rebuilt polytope is empty or invalid.
HalfspaceMesh polytope_mesh(const TopoMap& map, const MapPolytope& polytope, PoseSet poses);

}  // namespace topomap::mapping
