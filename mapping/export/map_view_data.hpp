#pragma once
/// \file
/// The data of the 3D viewer (`topomap view`, docs/formats.md "The viewer's data"): one JSON object with
/// every polytope's mesh under both pose sets, both trajectories, the connectivity, the loop closures, and
/// optionally decimated keyframe points and a path query. The polytope geometry comes from the JSON
/// polytope object (map_json_polytope.hpp), so the viewer shows what `export --json` writes. World frame,
/// metres.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// What the viewer is asked to show beside the map itself.
struct ViewRequest {
  std::string map_file;        ///< shown as the map's name
  std::string poses = "both";  ///< initial state: "optimised", "odometry" or "both"
  std::size_t max_points = 0;  ///< keyframe points to include in total (evenly decimated); 0: none
  /// Accepted loop closures as (old keyframe, new keyframe); unset when the build recorded none.
  std::optional<std::vector<std::pair<KeyframeId, KeyframeId>>> loops;
  std::string loops_source;  ///< where the loops came from (a metrics.json), or why they are unknown
  /// A path query from .first to .second (world frame, metres), answered on the optimised map.
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> path;
};

/// What was put in the data, for the command's report.
struct ViewStats {
  std::size_t polytopes = 0;
  std::size_t odometry_rigid = 0;  ///< polytopes placed rigidly with their anchor before optimisation
  std::size_t points = 0;
  bool path_found = false;
  std::string path_text;  ///< the path's length and polytope chain, or why there is none
};

/// Mesh vertices are rounded to this in the data (metres): far below what a screen shows, and it keeps
/// the numbers short.
constexpr double kViewCoordinateStep = 1e-4;

/// The viewer's JSON object. Throws std::invalid_argument when a loop names a keyframe that is not in
/// the map, std::runtime_error naming the polytope when one cannot be meshed under the optimised poses
/// (a loaded map always can).
std::string view_data_json(const TopoMap& map, const ViewRequest& request, ViewStats& stats);

}  // namespace topomap::mapping
