#pragma once
/// \file
/// The frame loop of `topomap build`: read each scan, skip and count the ones that cannot be used (not
/// readable, too large for memory, observed too little), give the others to the odometry and the keyframe
/// manager, and stop at the next frame when a signal asks.

#include <string>
#include <vector>

#include "io/kitti_sequence.hpp"
#include "mapping/keyframe_manager.hpp"
#include "mapping/scan_odometry.hpp"

namespace topomap::tools {

/// What the loop did, for the outputs and the console.
struct FrameRun {
  std::vector<std::size_t> frames;    ///< positions in the sequence of the frames processed
  std::vector<double> times;          ///< their times, seconds
  io::Poses T_odom;                   ///< their odometry poses
  std::size_t unreadable = 0;         ///< frames whose scan could not be read (io::IoError)
  std::size_t out_of_memory = 0;      ///< frames whose reading or odometry ran out of memory
  std::size_t unobserved = 0;         ///< frames whose scan observed too little (mapping::why_unobserved)
  std::size_t dropped_nonfinite = 0;  ///< points with NaN or Inf coordinates, over the frames read
  std::string first_skip;             ///< the first skipped frame and why, for an error message
  bool interrupted = false;           ///< a signal stopped the loop with frames left
  double seconds = 0.0;               ///< wall time of the loop
};

/// Runs frames `first`..`last` (inclusive positions in `sequence`) through `odometry` (frames without a
/// pose) and `manager`. Skipped frames are named on standard error (the first few; then counted only).
FrameRun run_frames(const io::KittiSequence& sequence, std::size_t first, std::size_t last,
                    const mapping::MappingConfig& config, mapping::ScanOdometry& odometry,
                    mapping::KeyframeManager& manager, bool quiet);

}  // namespace topomap::tools
