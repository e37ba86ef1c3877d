#pragma once
/// \file
/// Hash of an integer grid cell, for the voxel and cell grids of mapping/.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace topomap::mapping {

/// Spatial hash with the large primes of Teschner et al. (2003).
struct CellHash {
  std::size_t operator()(const Eigen::Vector3i& c) const {
    return static_cast<std::size_t>(static_cast<std::uint64_t>(c.x()) * 73856093u ^
                                    static_cast<std::uint64_t>(c.y()) * 19349669u ^
                                    static_cast<std::uint64_t>(c.z()) * 83492791u);
  }
};

}  // namespace topomap::mapping
