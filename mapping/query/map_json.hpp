#pragma once
/// \file
/// The map and its polytopes as JSON for planners (docs/formats.md, "JSON for planners"): one versioned
/// schema whose polytope object (halfspaces, vertices, faces, interior point and depth, volume, anchor
/// keyframe, neighbours) is made by one function and shared by `topomap query MAP polytope ID`,
/// `topomap query MAP path ... --json` and `topomap export MAP --json FILE`. World frame, metres.

#include <string>

#include "mapping/geometry/map_geometry.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// Version of the JSON schema (the `schema_version` of every document); raised when a field changes
/// meaning or goes away (new fields may be added within a version).
constexpr int kJsonSchemaVersion = 1;
/// The `schema` of every document; `document` says which one: "polytope", "path" or "map".
constexpr const char* kJsonSchemaName = "topomap-json";

/// "optimised" (also spelt "optimized") or "odometry"; anything else throws std::invalid_argument naming
/// `option` and the text.
PoseSet parse_pose_set(const std::string& text, const std::string& option);

/// "optimised" or "odometry".
const char* pose_set_name(PoseSet poses);

/// `topomap query MAP polytope ID --json`: {schema, schema_version, poses, polytope}. The polytope's
/// geometry is rebuilt under `poses` (the stored halfspaces for the optimised poses). Throws
/// std::out_of_range when `id` is not in the map, std::runtime_error when the polytope cannot be rebuilt
/// under `poses` (empty or unbounded), both naming the polytope.
std::string polytope_document(const TopoMap& map, PolytopeId id, PoseSet poses);

/// The same polytope as text for a person: id, anchor, depth, volume, neighbours, halfspaces, vertices.
std::string polytope_text(const TopoMap& map, PolytopeId id, PoseSet poses);

/// `topomap export MAP --json FILE`: the whole map under the optimised poses (every polytope object,
/// the connectivity edges with their overlap points, both pose sets of every keyframe).
std::string map_document(const TopoMap& map);

}  // namespace topomap::mapping
