#include "mapping/pipeline/revisit.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace topomap::mapping {

namespace {

std::uint64_t cell_key(std::int64_t x, std::int64_t y) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
}

}  // namespace

std::vector<RevisitSegment> revisit_segments(const std::vector<std::size_t>& frames, const io::Poses& truth,
                                             const RevisitOptions& options) {
  std::vector<Eigen::Vector2d> xy;
  std::vector<double> along;  // true path length up to each frame, metres
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i] >= truth.size())
      throw std::out_of_range("revisit_segments: frame " + std::to_string(frames[i]) +
                              " but the ground truth has " + std::to_string(truth.size()) + " poses");
    const Eigen::Vector3d p = truth[frames[i]].translation();
    along.push_back(i == 0 ? 0.0 : along.back() + (p - truth[frames[i - 1]].translation()).norm());
    xy.push_back(p.head<2>());
  }
  // Frames on a grid of radius-sized cells: the candidates of a frame are in the 3 x 3 cells around it.
  const double cell = options.radius_m;
  const auto cell_of = [cell](const Eigen::Vector2d& p) {
    return std::make_pair(static_cast<std::int64_t>(std::floor(p.x() / cell)),
                          static_cast<std::int64_t>(std::floor(p.y() / cell)));
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  std::vector<char> revisit(frames.size(), 0);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto [cx, cy] = cell_of(xy[i]);
    for (std::int64_t dx = -1; dx <= 1 && !revisit[i]; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && !revisit[i]; ++dy) {
        const auto it = grid.find(cell_key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (const std::size_t j : it->second) {
          if (along[i] - along[j] >= options.min_path_gap_m && (xy[i] - xy[j]).norm() <= options.radius_m) {
            revisit[i] = 1;
            break;
          }
        }
      }
    grid[cell_key(cx, cy)].push_back(i);
  }
  std::vector<RevisitSegment> segments;
  std::vector<std::pair<std::size_t, std::size_t>> runs;  // [first, last] positions in `frames`
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!revisit[i]) continue;
    if (!runs.empty() && i - runs.back().second <= options.merge_gap_frames)
      runs.back().second = i;
    else
      runs.emplace_back(i, i);
  }
  for (const auto& [a, b] : runs)
    if (along[b] - along[a] >= options.min_length_m) segments.push_back({frames[a], frames[b], 0});
  return segments;
}

void count_segment_loops(std::vector<RevisitSegment>& segments,
                         const std::vector<std::size_t>& keyframe_frames,
                         const std::vector<std::pair<KeyframeId, KeyframeId>>& loops) {
  for (const auto& loop : loops) {
    if (loop.second >= keyframe_frames.size())
      throw std::out_of_range("count_segment_loops: loop to keyframe " + std::to_string(loop.second) +
                              " of " + std::to_string(keyframe_frames.size()));
    const std::size_t frame = keyframe_frames[loop.second];
    for (RevisitSegment& s : segments)
      if (frame >= s.first_frame && frame <= s.last_frame) ++s.loops;
  }
}

}  // namespace topomap::mapping
