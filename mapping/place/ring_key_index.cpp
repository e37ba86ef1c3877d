#include "mapping/place/ring_key_index.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace topomap::mapping {

void RingKeyIndex::add(KeyframeId id, const std::vector<float>& key) {
  if (key.size() != static_cast<std::size_t>(dimensions_))
    throw std::invalid_argument("ring key of " + std::to_string(key.size()) + " values; the index holds " +
                                std::to_string(dimensions_));
  keys_.insert(keys_.end(), key.begin(), key.end());
  ids_.push_back(id);
}

std::vector<std::pair<float, KeyframeId>> RingKeyIndex::nearest(const std::vector<float>& key,
                                                                std::size_t count, KeyframeId max_id) const {
  std::vector<std::pair<float, KeyframeId>> all;
  if (key.size() != static_cast<std::size_t>(dimensions_) || count == 0) return all;
  const auto d = static_cast<std::size_t>(dimensions_);
  all.reserve(ids_.size());
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (ids_[i] > max_id) continue;
    const float* k = &keys_[i * d];
    float sum = 0.0f;
    for (std::size_t j = 0; j < d; ++j) {
      const float diff = k[j] - key[j];
      sum += diff * diff;
    }
    all.emplace_back(sum, ids_[i]);
  }
  const std::size_t keep = std::min(count, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(keep), all.end());
  all.resize(keep);
  return all;
}

void PlaceDatabase::add(KeyframeId id, const std::vector<Eigen::Vector3d>& points_local) {
  if (id < contexts_.size())
    throw std::invalid_argument("place database: keyframe " + std::to_string(id) + " described twice");
  contexts_.resize(static_cast<std::size_t>(id) + 1);
  contexts_[id] = make_scan_context(points_local, options_);
  index_.add(id, contexts_[id].ring_key);
}

ScanContextMatch PlaceDatabase::compare(KeyframeId query, KeyframeId candidate) const {
  if (!has(query) || !has(candidate)) return {};
  return compare_scan_contexts(contexts_[query], contexts_[candidate]);
}

std::vector<PlaceMatch> PlaceDatabase::matches(KeyframeId query, KeyframeId max_id,
                                               std::size_t ring_neighbours, double max_distance) const {
  std::vector<PlaceMatch> out;
  if (!has(query)) return out;
  for (const auto& [key_distance, id] : index_.nearest(contexts_[query].ring_key, ring_neighbours, max_id)) {
    const ScanContextMatch m = compare_scan_contexts(contexts_[query], contexts_[id]);
    if (m.distance <= max_distance) out.push_back({id, m});
  }
  std::sort(out.begin(), out.end(),
            [](const PlaceMatch& a, const PlaceMatch& b) { return a.match.distance < b.match.distance; });
  return out;
}

}  // namespace topomap::mapping
