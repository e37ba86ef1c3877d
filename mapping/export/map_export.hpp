#pragma once
/// \file
/// Views of a map a person can open: a coloured PLY mesh of the polytopes with the keyframe trajectory
/// (MeshLab, CloudCompare), and an SVG top view of trajectory and polytope footprints, before and after
/// deformation side by side when the odometry and optimised poses differ, with a legend, polytope ids,
/// loop-closure edges, the start, the ground truth when known, and both trajectories overlaid.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mapping/export/map_export_loops.hpp"
#include "mapping/export/map_export_truth.hpp"
#include "mapping/geometry/map_geometry.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

struct ExportStats {
  std::size_t polytopes_drawn = 0;
  std::size_t polytopes_skipped = 0;  ///< could not be rebuilt under the chosen poses
  std::vector<std::string> skipped;   ///< why, one line per skipped polytope
  bool side_by_side = false;          ///< SVG: before and after deformation were both drawn
  // The SVG top view only:
  std::size_t ids_labelled = 0;      ///< polytope ids written in the last map panel (none overlap)
  std::size_t loop_edges_drawn = 0;  ///< loop-closure lines over every panel
  std::size_t legend_entries = 0;
  bool ground_truth_drawn = false;
  double overlay_zoom = 0.0;          ///< the overlay panel's magnification over the map panels; 0: none
  KeyframeId overlay_keyframe = 0;    ///< the overlay is centred on this keyframe's correction
  double largest_correction_m = 0.0;  ///< |optimised - odometry| position of that keyframe, x-y, metres
};

/// What the top view shows beside the map.
struct TopViewOptions {
  std::string map_name = "map";  ///< in the title
  std::optional<LoopPairs> loops;
  std::string loops_source;                   ///< where the loops came from, or why they are unknown
  const GroundTruth* ground_truth = nullptr;  ///< drawn when set
  std::string no_ground_truth;                ///< why there is none (the title says it)
};

/// An ASCII PLY: per polytope its triangulated faces in one colour, then the keyframe positions as
/// vertices joined by edges (element "edge"), all placed by `poses`. What was drawn goes into `stats`.
std::string ply_document(const TopoMap& map, PoseSet poses, ExportStats& stats);

/// An SVG top view (x right, y up, metres with a scale bar): footprints (the convex hull of each
/// polytope's vertices projected on z = 0) with their ids where they fit without overlapping, the
/// trajectory, its keyframes and start, loop-closure edges (`options.loops`) and the ground truth
/// (`options.ground_truth`, placed by matching the first keyframe), a title saying which poses, and a
/// legend. When some keyframe's odometry pose differs from its optimised pose, two panels share one
/// scale: the map placed by the odometry poses (polytopes rebuilt from their references) and the
/// optimised map; a third overlays both trajectories, zoomed on the keyframe the optimisation moved most
/// so that the correction is at least a tenth of the panel. Element classes (`footprint`, `polytope-id`,
/// `trajectory`, `keyframe`, `loop-edge`, `ground-truth`, `start`, `legend-entry`) let a program read it.
std::string svg_document(const TopoMap& map, ExportStats& stats, const TopViewOptions& options = {});

/// ply_document written atomically (io::write_file_atomically): a failed write throws io::IoError naming
/// the file and leaves a previous file at `path` byte-identical.
ExportStats write_ply(const TopoMap& map, const std::string& path, PoseSet poses = PoseSet::optimised);

/// svg_document written atomically, as write_ply.
ExportStats write_svg(const TopoMap& map, const std::string& path, const TopViewOptions& options = {});

/// One polytope's geometry under `poses`: the stored halfspaces for PoseSet::optimised, planes rebuilt
/// from the references otherwise. Not ok (with the reason) when the rebuilt polytope is empty or invalid.
HalfspaceMesh polytope_mesh(const TopoMap& map, const MapPolytope& polytope, PoseSet poses);

}  // namespace topomap::mapping
