#pragma once
/// \file
/// Internal to mapping/: the JSON polytope object of map_json.hpp as an nlohmann::json value, so that
/// the path answer (map_query_report.cpp) and the documents of map_json.cpp embed the same object.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "mapping/geometry/map_geometry.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// [x, y, z].
nlohmann::json vector_json(const Eigen::Vector3d& p);

/// For every polytope, the ids of the polytopes it shares an edge with (ascending).
std::vector<std::vector<PolytopeId>> neighbour_lists(const TopoMap& map);

/// The polytope object (docs/formats.md): its geometry rebuilt under `poses` and its `neighbours`.
/// Throws std::runtime_error naming the polytope and the pose set when it cannot be rebuilt.
nlohmann::json polytope_json(const TopoMap& map, const MapPolytope& polytope, PoseSet poses,
                             const std::vector<PolytopeId>& neighbours);

}  // namespace topomap::mapping
