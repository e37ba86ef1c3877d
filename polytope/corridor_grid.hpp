#pragma once
/// \file
/// Internal to the corridor: the cloud sorted once into a uniform grid (counting sort, O(n)), so that each
/// seed's local box is cropped by visiting only the cells it overlaps instead of every point.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "polytope/polytope.hpp"

namespace topomap::polytope::detail {

class CloudGrid {
 public:
  /// Sorts the finite points of `points` into cells of about `cell_m` metres (larger when the cloud's
  /// extent would need more than ~4 million cells). Non-finite points are dropped.
  void build(const std::vector<Eigen::Vector3d>& points, double cell_m);

  bool empty() const { return sorted_.empty(); }
  std::size_t size() const { return sorted_.size(); }
  /// The box of the finite points (world frame, metres); meaningless when empty().
  const Box& extent() const { return extent_; }
  /// Appends to `out` (after clearing it) every point inside `box` (closed).
  void crop(const Box& box, std::vector<Eigen::Vector3d>& out) const;
  /// Distance from x to the nearest point within `radius` of it, or +infinity; `nearest` is that point.
  double nearest_within(const Eigen::Vector3d& x, double radius, Eigen::Vector3d* nearest = nullptr) const;

 private:
  /// Cell range [lo, hi] (inclusive, per axis) overlapping [min, max]; false when it misses the grid.
  /// Calls visit(point) for every sorted point in the cells that meet [min, max] (a superset of the
  /// points inside: callers test the exact condition). Each row's cells lo.x..hi.x are contiguous.
  template <class Visit>
  void for_each_candidate(const Eigen::Vector3d& min, const Eigen::Vector3d& max, Visit&& visit) const;
  bool cell_range(const Eigen::Vector3d& min, const Eigen::Vector3d& max, Eigen::Array3i& lo,
                  Eigen::Array3i& hi) const;

  Box extent_;
  double cell_ = 1.0;
  Eigen::Array3i cells_ = Eigen::Array3i::Ones();
  std::vector<std::uint32_t> cell_begin_;  ///< CSR: cell c holds sorted_[cell_begin_[c], cell_begin_[c+1])
  std::vector<Eigen::Vector3d> sorted_;
};

}  // namespace topomap::polytope::detail
