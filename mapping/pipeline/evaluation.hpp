#pragma once
/// \file
/// Ground-truth evaluation of a map (for simulated sequences, which have a true trajectory and world).

#include <functional>
#include <optional>
#include <vector>

#include "io/kitti_files.hpp"
#include "mapping/geometry/map_geometry.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// RMSE of keyframe positions against `T_world_lidar_truth` (indexed by frame index), metres. The
/// estimate is expressed in the truth's frame by matching the first keyframe's pose.
double ate_rmse(const TopoMap& map, const io::Poses& T_world_lidar_truth, PoseSet which);

/// The map with every keyframe at its odometry pose and the polytopes deformed accordingly: what the
/// map would be without loop closure.
TopoMap placed_by_odometry(const TopoMap& map);

/// The map with every keyframe at its true pose (expressed in the map's world by matching the first
/// keyframe): what remains inside then is the method's own error, not the trajectory's.
TopoMap placed_by_truth(const TopoMap& map, const io::Poses& T_world_lidar_truth);

/// Asked between steps of a long evaluation; true ends it early (a signal, say).
using StopRequested = std::function<bool()>;

/// Surface samples (truth frame, metres) lying more than `depth` metres inside any polytope of `map`,
/// after matching the map's first keyframe to its true pose. Each sample counts once. `stop` (may be
/// empty) is asked before each polytope and every 65,536 surface samples: when it answers true, the
/// count is abandoned and nullopt returned, so that a signal ends the evaluation within milliseconds.
std::optional<std::size_t> points_inside(const TopoMap& map, const io::Poses& T_world_lidar_truth,
                                         const std::vector<Eigen::Vector3d>& surface_truth, double depth,
                                         const StopRequested& stop = {});

}  // namespace topomap::mapping
