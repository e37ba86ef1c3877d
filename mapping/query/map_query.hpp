#pragma once
/// \file
/// Queries on a map: which polytopes contain a point, and shortest collision-free paths through the
/// overlap graph. The index is built once after loading (adjacency, components, a grid over the boxes).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// A polyline through free space: segment k (waypoints[k] -> waypoints[k+1]) lies in polytopes[k], so by
/// convexity the whole polyline is inside the map's free space. Waypoints between polytopes are the
/// deepest points of their overlaps (world frame, metres).
struct FreePath {
  bool found = false;
  std::string reason;  ///< why there is no path (when !found)
  std::vector<Eigen::Vector3d> waypoints;
  std::vector<PolytopeId> polytopes;  ///< one per segment
  double length_m = 0.0;
};

class MapIndex {
 public:
  /// Keeps a reference to `map`, which must outlive the index and not change.
  explicit MapIndex(const TopoMap& map);

  const TopoMap& map() const { return map_; }
  /// Polytopes containing x (world frame, within 1e-9 m), ascending ids.
  std::vector<PolytopeId> containing(const Eigen::Vector3d& x_world) const;
  /// Number of connected components of the overlap graph (an isolated polytope is one).
  std::size_t components() const { return component_count_; }
  std::uint32_t component_of(PolytopeId id) const { return component_[id]; }
  bool known(std::int64_t id) const {
    return id >= 0 && static_cast<std::size_t>(id) < map_.polytopes.size();
  }

  /// Shortest path by length from `from` to `to` starting in any polytope containing `from` and ending in
  /// any containing `to`.
  FreePath path(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  /// Shortest path from polytope i's interior point to polytope j's (both must be known).
  FreePath path_between(PolytopeId i, PolytopeId j) const;

 private:
  FreePath search(const Eigen::Vector3d& from, const std::vector<PolytopeId>& start,
                  const Eigen::Vector3d& to, const std::vector<PolytopeId>& goal) const;
  void build_grid();
  void build_components();
  std::size_t cell_of(double x, double y) const;

  const TopoMap& map_;
  std::vector<std::size_t> incident_begin_;  ///< CSR: edges touching polytope k are
  std::vector<std::uint32_t> incident_;      ///< incident_[incident_begin_[k] .. incident_begin_[k+1])
  std::vector<std::uint32_t> component_;
  std::size_t component_count_ = 0;
  // Uniform grid over x, y of the polytopes' bounding boxes, CSR as above.
  Eigen::Vector2d grid_origin_ = Eigen::Vector2d::Zero();
  double cell_m_ = 1.0;
  std::size_t cells_x_ = 0, cells_y_ = 0;
  std::vector<std::size_t> cell_begin_;
  std::vector<std::uint32_t> cell_polytopes_;
};

}  // namespace topomap::mapping
