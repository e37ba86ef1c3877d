#pragma once
/// \file
/// The answers of `topomap query` as text for a person or as one JSON object (docs/formats.md lists
/// the fields). Every answer is an answer: unknown ids, points outside the map and disconnected pairs
/// are reported in it, not thrown.

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "mapping/query/map_query.hpp"

namespace topomap::mapping {

/// Counts, connected components, total and mean volume; JSON adds polytope_list (id, keyframe, volume,
/// interior).
std::string report_info(const MapIndex& index, bool json);
/// The polytopes containing x (world frame, metres).
std::string report_contains(const MapIndex& index, const Eigen::Vector3d& x, bool json);
/// Whether polytopes i and j are connected through free space, with the polytope path.
std::string report_connected(const MapIndex& index, std::int64_t i, std::int64_t j, bool json);
/// The shortest free-space path from `from` to `to`: waypoints and the polytope of each segment.
std::string report_path(const MapIndex& index, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                        bool json);

}  // namespace topomap::mapping
