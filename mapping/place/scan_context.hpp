#pragma once
/// \file
/// A place descriptor of a keyframe's bird's-eye structure, after Kim and Kim, "Scan Context: Egocentric
/// Spatial Descriptor for Place Recognition within 3D Point Cloud Map" (IROS 2018): the plane around the
/// sensor is cut into rings (range) and sectors (azimuth), and each bin keeps the largest height above
/// the ground of the points that fall in it. A yaw of the sensor shifts the sectors circularly, so two
/// views of one place compare by the best column shift, which also gives the yaw between them; the
/// per-ring occupancy (the ring key) does not change with yaw at all and serves retrieval.

#include <Eigen/Core>
#include <vector>

namespace topomap::mapping {

struct ScanContextOptions {
  int rings = 20;               ///< radial bins out to max_range
  int sectors = 60;             ///< azimuth bins (6 degrees each by default)
  double max_range = 80.0;      ///< metres; farther points are left out
  double sensor_height = 1.73;  ///< sensor above the ground, metres: bin values are z + this
  /// Bins whose highest point is less than this above the ground count as empty: the ground itself
  /// (with its noise and slope) would otherwise fill every bin and say nothing about the place. Metres.
  double ground_clearance = 0.3;
};

/// The descriptor of one cloud. Bins are stored by sector (column), each column `rings` values, so a
/// column shift moves whole contiguous blocks.
struct ScanContext {
  int rings = 0, sectors = 0;
  std::vector<float> bins;         ///< sectors x rings, height above the ground in metres, 0 when empty
  std::vector<float> ring_key;     ///< per ring, the fraction of its sectors occupied: yaw-invariant
  std::vector<float> column_norm;  ///< Euclidean norm of each column (0 for an empty column)

  float bin(int ring, int sector) const {
    return bins[static_cast<std::size_t>(sector) * static_cast<std::size_t>(rings) +
                static_cast<std::size_t>(ring)];
  }
};

/// The descriptor of `points_local` (sensor frame, metres, z up). Non-finite points are skipped.
ScanContext make_scan_context(const std::vector<Eigen::Vector3d>& points_local,
                              const ScanContextOptions& options);

struct ScanContextMatch {
  double distance = 1.0;  ///< in [0, 1]: mean cosine distance of the columns, 0 for identical views
  int shift = 0;          ///< sectors: column j of the query matches column j + shift of the candidate
  double yaw = 0.0;       ///< radians, in (-pi, pi]: the query frame's rotation in the candidate's frame
};

/// Compares two descriptors of the same dimensions over every column shift; the distance of the best
/// shift. Columns empty in either descriptor do not count; fewer than a quarter of the sectors occupied
/// in both gives distance 1 (too little structure to say anything).
ScanContextMatch compare_scan_contexts(const ScanContext& query, const ScanContext& candidate);

}  // namespace topomap::mapping
