#pragma once
/// \file
/// What `topomap query MAP info` says of a map beyond its counts: where it is (extent), how far its
/// trajectory runs, which frames and time span it covers, and how it was built (its configuration).

#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

struct MapSummary {
  Eigen::Vector3d extent_min = Eigen::Vector3d::Zero();  ///< box of polytope vertices and keyframes, world, m
  Eigen::Vector3d extent_max = Eigen::Vector3d::Zero();
  double trajectory_length_m = 0.0;             ///< keyframe to keyframe, optimised poses, metres
  std::size_t first_frame = 0, last_frame = 0;  ///< sequence positions of the first and last keyframe
  double duration_s = 0.0;                      ///< last keyframe time minus first, seconds
  nlohmann::json configuration = nlohmann::json::object();  ///< the build's configuration, key -> value
};

/// The summary of `map` (an empty map gives zeros and its configuration).
MapSummary summarise(const TopoMap& map);

/// One line for a person: the configuration keys that shape the polytopes and the loops.
std::string configuration_text(const nlohmann::json& configuration);

}  // namespace topomap::mapping
