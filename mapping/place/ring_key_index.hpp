#pragma once
/// \file
/// Retrieval of place candidates: every keyframe's Scan Context (mapping/place/scan_context.hpp), searched by
/// its ring key first (yaw-invariant, a few tens of numbers) and then compared in full over the column
/// shifts for the few nearest. The ring-key search is brute force: at 5000 keyframes of 20 rings it is
/// 100 000 multiply-adds a query, some tens of microseconds (docs/benchmarks.md), below a tree's gain.

#include <vector>

#include "mapping/model/keyframe.hpp"
#include "mapping/place/scan_context.hpp"

namespace topomap::mapping {

/// Ring keys of keyframes, nearest-neighbour searched in Euclidean distance.
class RingKeyIndex {
 public:
  explicit RingKeyIndex(int dimensions) : dimensions_(dimensions) {}
  /// Adds `key` (`dimensions` values) for keyframe `id`.
  void add(KeyframeId id, const std::vector<float>& key);
  /// The `count` keys nearest to `key` among keyframes with id <= `max_id`, nearest first, as
  /// (squared distance, id).
  std::vector<std::pair<float, KeyframeId>> nearest(const std::vector<float>& key, std::size_t count,
                                                    KeyframeId max_id) const;
  std::size_t size() const { return ids_.size(); }

 private:
  int dimensions_;
  std::vector<float> keys_;  ///< size() x dimensions_
  std::vector<KeyframeId> ids_;
};

/// A place match from the descriptor: keyframe, distance and the yaw of the query in its frame.
struct PlaceMatch {
  KeyframeId keyframe = 0;
  ScanContextMatch match;
};

/// The descriptors of a run's keyframes, by keyframe id.
class PlaceDatabase {
 public:
  explicit PlaceDatabase(const ScanContextOptions& options) : options_(options), index_(options.rings) {}

  /// Describes keyframe `id` (ids must arrive in increasing order, one descriptor each).
  void add(KeyframeId id, const std::vector<Eigen::Vector3d>& points_local);
  bool has(KeyframeId id) const { return id < contexts_.size() && !contexts_[id].bins.empty(); }
  const ScanContext& context(KeyframeId id) const { return contexts_.at(id); }

  /// Keyframes with id <= `max_id` whose descriptor matches `query`'s within `max_distance`: the
  /// `ring_neighbours` nearest ring keys compared in full, best first.
  std::vector<PlaceMatch> matches(KeyframeId query, KeyframeId max_id, std::size_t ring_neighbours,
                                  double max_distance) const;
  /// The full comparison of two described keyframes (query in candidate's frame).
  ScanContextMatch compare(KeyframeId query, KeyframeId candidate) const;

 private:
  ScanContextOptions options_;
  RingKeyIndex index_;
  std::vector<ScanContext> contexts_;
};

}  // namespace topomap::mapping
