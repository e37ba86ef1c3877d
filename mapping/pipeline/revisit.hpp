#pragma once
/// \file
/// Revisit segments of a ground-truth trajectory: the stretches where the vehicle drives again where it
/// drove before, which a complete loop closure closes each at least once (metrics.json revisit_*).

#include <utility>
#include <vector>

#include "io/kitti_files.hpp"
#include "mapping/model/keyframe.hpp"

namespace topomap::mapping {

/// What counts as a revisit. Distances are x-y (world frame of the truth, z up): KITTI's ground truth
/// puts passes of one road up to 6 m apart in height (08), which is still the same place.
struct RevisitOptions {
  double radius_m = 5.0;          ///< a frame within this of an earlier frame...
  double min_path_gap_m = 100.0;  ///< ...at least this far back along the true path is a revisit frame
  /// Runs of revisit frames fewer than this many processed frames apart are one segment (a pass that
  /// wanders in and out of the radius is one revisit).
  std::size_t merge_gap_frames = 20;
  /// Shorter runs (of true path, metres) are not revisits: crossing an earlier road at an intersection.
  double min_length_m = 20.0;
};

/// A maximal run of revisit frames (after merging), as sequence frame indices, and the accepted loops whose
/// new keyframe lies in it.
struct RevisitSegment {
  std::size_t first_frame = 0, last_frame = 0;
  std::size_t loops = 0;
};

/// The revisit segments of the frames `frames` (ascending sequence positions) under their true poses
/// `truth[frames[i]]`. Throws std::out_of_range when the truth has no pose for a frame.
std::vector<RevisitSegment> revisit_segments(const std::vector<std::size_t>& frames, const io::Poses& truth,
                                             const RevisitOptions& options = {});

/// Counts into each segment the loops (old, new keyframe) whose new keyframe's frame
/// (`keyframe_frames[new]`) lies in it.
void count_segment_loops(std::vector<RevisitSegment>& segments,
                         const std::vector<std::size_t>& keyframe_frames,
                         const std::vector<std::pair<KeyframeId, KeyframeId>>& loops);

}  // namespace topomap::mapping
