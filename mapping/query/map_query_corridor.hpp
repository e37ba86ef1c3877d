#pragma once
/// \file
/// Corridors as JSON (docs/formats.md, "Corridor JSON"): the corridor polytope object, made by one
/// function for `topomap corridor --out` (polytopes generated along a path in a cloud) and for
/// `topomap query MAP corridor ...` (the polytope chain of a free-space path through a map). World frame
/// (the cloud's frame for `topomap corridor`), metres.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mapping/query/map_query.hpp"

namespace topomap::mapping {

/// `schema` of the corridor documents, and its version (raised when a field changes meaning or goes away).
constexpr const char* kCorridorSchemaName = "topomap-corridor";
constexpr int kCorridorSchemaVersion = 1;

/// What the corridor polytope object is made of. {x : A x <= b}, unit normals.
struct CorridorPolytope {
  Eigen::MatrixX3d A;
  Eigen::VectorXd b;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;             ///< counter-clockwise seen from outside
  Eigen::Vector3d seed = Eigen::Vector3d::Zero();  ///< the point of the path it was made for (inside it)
  Eigen::Vector3d interior = Eigen::Vector3d::Zero();
  double depth_m = 0.0;  ///< radius of the largest inscribed ball, centred at interior
  double volume_m3 = 0.0;
  /// With the next polytope of the chain (none for the last): a deepest point of both, and its depth.
  std::optional<std::pair<Eigen::Vector3d, double>> overlap_with_next;
};

/// {halfspaces: [[nx, ny, nz, d], ...] (n.x <= d), vertices, faces, seed, interior, depth_m, volume_m3,
/// overlap_with_next: {point, depth_m} or null}.
nlohmann::json corridor_polytope_json(const CorridorPolytope& p);

/// `topomap query MAP corridor X1 Y1 Z1 X2 Y2 Z2`: the polytopes of the shortest free-space path (as
/// report_path finds it) in path order, each with its halfspaces, and the deepest point of each
/// consecutive pair's overlap (the deepest-point LP). JSON: {schema, schema_version, document: corridor,
/// from, to, found, reason (when not found), waypoints, length_m, polytope_ids, polytopes}.
std::string report_corridor(const MapIndex& index, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                            bool json);

}  // namespace topomap::mapping
