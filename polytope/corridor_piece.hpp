#pragma once
/// \file
/// Internal to the corridor: one polytope at a point of the path (crop, generate, shrink by the margin),
/// the checks of the input, and the independent coverage check.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/corridor.hpp"
#include "polytope/corridor_grid.hpp"
#include "polytope/corridor_path.hpp"

namespace topomap::polytope::detail {

/// "waypoint K (x, y, z)".
std::string waypoint_name(const Polyline& path, std::size_t k);

/// Throws std::invalid_argument naming the first option out of its range (corridor_limits).
void validate_options(const CorridorOptions& options);

/// Throws as validate_corridor_input says, on a built grid.
void validate_input(const CloudGrid& grid, const std::vector<Eigen::Vector3d>& path,
                    const CorridorOptions& options);

/// {x : A x <= b - margin} with vertices, faces, volume and interior point; `seed` must be strictly inside
/// it. Returns false when it is not (nothing is left of the polytope around the seed).
bool shrink_polytope(Polytope& p, double margin, const Eigen::Vector3d& seed, ConvexHull3& hull);

/// The seeding test (corridor.cpp, kPredicted): true when `exit` lies in the local box of `seed` at least
/// the margin + 0.05 m inside, and no point of the cloud is in the closed ball with the segment exit-seed
/// as diameter. A prediction that the polytope seeded there holds `exit`, not a guarantee: every
/// candidate is still checked exactly.
bool likely_holds(const CloudGrid& grid, const Eigen::Vector3d& exit, const Eigen::Vector3d& seed,
                  const CorridorOptions& options);

/// Makes the piece seeded at arc length s of the path. Keeps its buffers between calls.
class PieceMaker {
 public:
  PieceMaker(const CloudGrid& grid, const Polyline& path, const CorridorOptions& options,
             CorridorTimings& timings)
      : grid_(grid), path_(path), options_(options), timings_(timings) {
    local_.reserve(4096);
  }
  /// False when no polytope with the margin fits at that point; `why` then says why, in metres.
  bool make(double s, CorridorPiece& piece, std::string& why);
  CorridorTimings& timings() { return timings_; }

 private:
  const CloudGrid& grid_;
  const Polyline& path_;
  const CorridorOptions& options_;
  CorridorTimings& timings_;
  std::vector<Eigen::Vector3d> local_;
  ConvexHull3 hull_;
};

/// The first stretch [from, to] of the path (arc lengths) outside every piece (1e-9 m tolerance), or
/// from > to (an empty stretch) when the whole path is covered.
std::pair<double, double> first_gap(const Polyline& path, const std::vector<CorridorPiece>& pieces);

}  // namespace topomap::polytope::detail
