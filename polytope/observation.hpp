#pragma once
/// \file
/// Whether a cloud observed the space around a query point. A polytope is free only of the points it
/// was given: where a cloud holds no point, the polytope runs out to the bounding box, and that space was
/// never measured. An empty scan, an all-NaN file or a file of zeros would so give a box-sized "free"
/// polytope. Callers check the observation first and refuse (or skip the frame) when it is too thin.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "polytope/polytope.hpp"

namespace topomap::polytope {

/// How much of the surroundings of a query a cloud observed.
struct Observation {
  std::size_t points = 0;         ///< finite points farther than the near range from the query
  double azimuth_coverage = 0.0;  ///< fraction of the kAzimuthSectors sectors around the query (about the
                                  ///< z axis, input frame) that hold at least one of those points
};

/// The azimuth is divided into this many equal sectors (10 degrees each).
constexpr int kAzimuthSectors = 36;

/// What counts as observed. The defaults suit a 16-beam lidar (a VLP-16 turn gives about 28,000
/// points, its ground rings alone thousands in every direction); a forward-looking
/// sensor with a narrow field of view needs a smaller `min_azimuth_coverage`.
struct ObservationRule {
  std::size_t min_points = 1000;      ///< at least this many points (see Observation::points)
  double min_azimuth_coverage = 0.5;  ///< at least this fraction of the azimuth sectors, in [0, 1]
  /// Points closer than this to the query do not count (metres): a file of zeros puts every point on
  /// the sensor, which observes nothing.
  double near_range_m = 0.05;
};

/// Counts what `points_input` (input frame) observed around `query`. Points beyond the bounding box count
/// too: the ray to each crossed the box, so the box is measured in that direction (a KITTI scan's ground
/// lies below a box floor at -1.5 m, yet it is what shows that the space above it is empty). Non-finite
/// points are ignored. Linear in the points.
Observation observe(const std::vector<Eigen::Vector3d>& points_input, const Eigen::Vector3d& query,
                    double near_range_m);

/// "" when `seen` satisfies `rule`; otherwise why not, in the user's terms ("12 points within the box
/// (at least 1000 needed) ..."). Throws std::invalid_argument when the rule itself is out of range.
std::string why_unobserved(const Observation& seen, const ObservationRule& rule);

}  // namespace topomap::polytope
