#pragma once
/// \file
/// The largest set of mutually consistent loops, as the complement of a minimum vertex cover of the
/// graph whose edges join inconsistent loop pairs (a maximum clique of the consistency graph is a
/// maximum independent set of this, its complement).

#include <cstddef>
#include <utility>
#include <vector>

namespace topomap::posegraph {

struct VertexCover {
  std::vector<std::size_t> vertices;  ///< increasing
  std::size_t greedy_components = 0;  ///< components covered greedily rather than exactly
};

/// A vertex cover of the graph on `vertex_count` vertices with edges `pairs`: per connected component,
/// exact (branch and bound) when the component has at most `exact_limit` vertices (at most 64), otherwise
/// greedy (repeatedly take the vertex with the most uncovered edges; ties: the lower index), which is
/// within a factor ln(max degree) + 1 of the minimum.
VertexCover vertex_cover(std::size_t vertex_count,
                         const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                         std::size_t exact_limit);

}  // namespace topomap::posegraph
