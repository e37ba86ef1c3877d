#include "posegraph/max_consistent_set.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace topomap::posegraph {

namespace {

using Mask = std::uint64_t;

int popcount(Mask m) {
  return __builtin_popcountll(m);
}

/// Minimum vertex cover of the vertices in `left` (adjacency as bit masks) by branching on a vertex v of
/// largest degree: either v is in the cover, or all its neighbours are. `best` prunes branches that
/// cannot beat it.
void exact_cover(const std::vector<Mask>& adjacent, Mask left, Mask taken, Mask& best) {
  if (popcount(taken) >= popcount(best)) return;
  int v = -1, degree = 0;
  for (Mask m = left; m != 0; m &= m - 1) {
    const int u = __builtin_ctzll(m);
    const int d = popcount(adjacent[static_cast<std::size_t>(u)] & left);
    if (d > degree) degree = d, v = u;
  }
  if (v < 0) {  // no edge left
    best = taken;
    return;
  }
  const Mask bit = Mask{1} << v;
  // Each remaining edge needs a cover vertex: at least (edges / max degree) more.
  int edges = 0;
  for (Mask m = left; m != 0; m &= m - 1)
    edges += popcount(adjacent[static_cast<std::size_t>(__builtin_ctzll(m))] & left);
  edges /= 2;
  if (popcount(taken) + (edges + degree - 1) / degree >= popcount(best)) return;
  exact_cover(adjacent, left & ~bit, taken | bit, best);
  const Mask neighbours = adjacent[static_cast<std::size_t>(v)] & left;
  exact_cover(adjacent, left & ~bit & ~neighbours, taken | neighbours, best);
}

}  // namespace

VertexCover vertex_cover(std::size_t vertex_count,
                         const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                         std::size_t exact_limit) {
  if (exact_limit > 64) throw std::invalid_argument("vertex_cover: exact_limit above 64");
  std::vector<std::vector<std::size_t>> adjacent(vertex_count);
  for (const auto& [u, v] : pairs) {
    if (u >= vertex_count || v >= vertex_count || u == v)
      throw std::invalid_argument("vertex_cover: bad pair");
    adjacent[u].push_back(v);
    adjacent[v].push_back(u);
  }
  VertexCover cover;
  std::vector<bool> seen(vertex_count, false), in_cover(vertex_count, false);
  for (std::size_t start = 0; start < vertex_count; ++start) {
    if (seen[start] || adjacent[start].empty()) continue;
    std::vector<std::size_t> component = {start};
    seen[start] = true;
    for (std::size_t k = 0; k < component.size(); ++k) {
      for (const std::size_t u : adjacent[component[k]]) {
        if (!seen[u]) seen[u] = true, component.push_back(u);
      }
    }
    std::sort(component.begin(), component.end());
    if (component.size() <= exact_limit) {
      std::vector<Mask> masks(component.size(), 0);
      for (std::size_t k = 0; k < component.size(); ++k) {
        for (const std::size_t u : adjacent[component[k]]) {
          const auto at = std::lower_bound(component.begin(), component.end(), u) - component.begin();
          masks[k] |= Mask{1} << at;
        }
      }
      const Mask all = component.size() == 64 ? ~Mask{0} : (Mask{1} << component.size()) - 1;
      Mask best = all;  // every vertex: a cover, beaten by any smaller one
      exact_cover(masks, all, 0, best);
      for (std::size_t k = 0; k < component.size(); ++k) {
        if ((best >> k) & 1) in_cover[component[k]] = true;
      }
      continue;
    }
    ++cover.greedy_components;
    std::vector<std::size_t> degree(vertex_count, 0);
    for (const std::size_t u : component) degree[u] = adjacent[u].size();
    for (;;) {
      std::size_t pick = component.front();
      for (const std::size_t u : component) {
        if (degree[u] > degree[pick]) pick = u;
      }
      if (degree[pick] == 0) break;
      in_cover[pick] = true;
      degree[pick] = 0;
      for (const std::size_t u : adjacent[pick]) {
        if (!in_cover[u]) --degree[u];
      }
    }
  }
  for (std::size_t u = 0; u < vertex_count; ++u) {
    if (in_cover[u]) cover.vertices.push_back(u);
  }
  return cover;
}

}  // namespace topomap::posegraph
