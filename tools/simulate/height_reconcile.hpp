#pragma once
/// \file
/// One world under the whole trajectory. KITTI's ground truth (GPS/INS) comes back to places it drove
/// before at another height: 2-6 m lower on KITTI 08 frames 1640-1840 than on frames 77-238 beside them, a
/// 4.7 m climb over 1.4 m while nearly standing (08, frames 25-50). No ground lies the mounting height
/// below both, and a world with one ground per pass (ground_passes.hpp) sees the same obstacles from two
/// heights: a scan pair of such a revisit aligns its grounds, and its "truth" says they differ by metres.
/// The simulator's truth is therefore KITTI's poses with the heights reconciled: each pose's height moves
/// by a correction that changes smoothly along the path, the smallest (least squares) that leaves no two
/// poses in height conflict (GroundPassOptions::conflict_*, the rule that would cut a new pass). Positions
/// in x-y and orientations stay KITTI's.

#include <cstddef>

#include "io/kitti_files.hpp"
#include "tools/simulate/ground_passes.hpp"

namespace topomap::simulate {

struct HeightReconciliation {
  io::Poses T_world_lidar;         ///< the poses with reconciled heights
  std::size_t conflicts = 0;       ///< pose pairs in conflict before (0: the poses are returned unchanged)
  std::size_t conflicts_left = 0;  ///< pairs still in conflict after (their frames get passes of their own)
  double largest_correction_m = 0.0;
};

/// Reconciles the heights of `T_world_lidar` (world z up). Corrections c_i minimise
///   sum_i (c_i - c_{i-1})^2 / (kDriftPerMetre^2 ds_i) + sum_pairs (z_j + c_j - z_i - c_i - t_ij)^2 /
///   kPairSigma^2
/// over the pairs found in conflict (t_ij: their height difference clamped to what the rule allows), found
/// again on the corrected heights until none is left or kMaxRounds. ds_i: metres driven between poses.
HeightReconciliation reconcile_heights(const io::Poses& T_world_lidar, const GroundPassOptions& options);

}  // namespace topomap::simulate
