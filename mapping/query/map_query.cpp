#include "mapping/query/map_query.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

namespace topomap::mapping {

namespace {
constexpr double kContainsTolerance = 1e-9;  ///< metres

/// Fills CSR arrays from (key, value) pairs with keys in [0, keys).
void fill_csr(std::size_t keys, const std::vector<std::pair<std::size_t, std::uint32_t>>& pairs,
              std::vector<std::size_t>& begin, std::vector<std::uint32_t>& values) {
  begin.assign(keys + 1, 0);
  for (const auto& p : pairs) ++begin[p.first + 1];
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  values.resize(pairs.size());
  std::vector<std::size_t> next(begin.begin(), begin.end() - 1);
  for (const auto& p : pairs) values[next[p.first]++] = p.second;
}
}  // namespace

MapIndex::MapIndex(const TopoMap& map) : map_(map) {
  std::vector<std::pair<std::size_t, std::uint32_t>> pairs;
  pairs.reserve(2 * map.edges.size());
  for (std::uint32_t e = 0; e < map.edges.size(); ++e) {
    pairs.emplace_back(map.edges[e].i, e);
    pairs.emplace_back(map.edges[e].j, e);
  }
  fill_csr(map.polytopes.size(), pairs, incident_begin_, incident_);
  build_components();
  build_grid();
}

void MapIndex::build_components() {
  std::vector<std::uint32_t> parent(map_.polytopes.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const std::function<std::uint32_t(std::uint32_t)> root = [&](std::uint32_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  for (const OverlapEdge& e : map_.edges) parent[root(e.i)] = root(e.j);
  component_.assign(map_.polytopes.size(), 0);
  std::vector<std::uint32_t> label(map_.polytopes.size(), std::numeric_limits<std::uint32_t>::max());
  component_count_ = 0;
  for (std::uint32_t k = 0; k < map_.polytopes.size(); ++k) {
    std::uint32_t& l = label[root(k)];
    if (l == std::numeric_limits<std::uint32_t>::max()) l = static_cast<std::uint32_t>(component_count_++);
    component_[k] = l;
  }
}

void MapIndex::build_grid() {
  if (map_.polytopes.empty()) return;
  Eigen::Vector2d low = map_.polytopes.front().aabb_min.head<2>(),
                  high = map_.polytopes.front().aabb_max.head<2>();
  std::vector<double> sizes;
  for (const MapPolytope& p : map_.polytopes) {
    low = low.cwiseMin(p.aabb_min.head<2>());
    high = high.cwiseMax(p.aabb_max.head<2>());
    sizes.push_back((p.aabb_max - p.aabb_min).head<2>().maxCoeff());
  }
  std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
  cell_m_ = std::max(sizes[sizes.size() / 2], 1e-3);  // a typical polytope covers about 2 x 2 cells
  const Eigen::Vector2d extent = high - low;
  // Coarser cells when the map is sparse, so that the grid stays within 4 cells per polytope.
  const double max_cells = std::max<double>(64.0, 4.0 * static_cast<double>(map_.polytopes.size()));
  while ((std::floor(extent.x() / cell_m_) + 1) * (std::floor(extent.y() / cell_m_) + 1) > max_cells)
    cell_m_ *= 1.5;
  grid_origin_ = low;
  cells_x_ = static_cast<std::size_t>(std::floor(extent.x() / cell_m_)) + 1;
  cells_y_ = static_cast<std::size_t>(std::floor(extent.y() / cell_m_)) + 1;
  std::vector<std::pair<std::size_t, std::uint32_t>> pairs;
  for (const MapPolytope& p : map_.polytopes) {
    const auto x0 = static_cast<std::size_t>((p.aabb_min.x() - low.x()) / cell_m_);
    const auto y0 = static_cast<std::size_t>((p.aabb_min.y() - low.y()) / cell_m_);
    const std::size_t x1 =
        std::min(cells_x_ - 1, static_cast<std::size_t>((p.aabb_max.x() - low.x()) / cell_m_));
    const std::size_t y1 =
        std::min(cells_y_ - 1, static_cast<std::size_t>((p.aabb_max.y() - low.y()) / cell_m_));
    for (std::size_t y = y0; y <= y1; ++y)
      for (std::size_t x = x0; x <= x1; ++x) pairs.emplace_back(y * cells_x_ + x, p.id);
  }
  fill_csr(cells_x_ * cells_y_, pairs, cell_begin_, cell_polytopes_);
}

std::size_t MapIndex::cell_of(double x, double y) const {
  const double cx = std::floor((x - grid_origin_.x()) / cell_m_),
               cy = std::floor((y - grid_origin_.y()) / cell_m_);
  if (!(cx >= 0.0 && cy >= 0.0 && cx < static_cast<double>(cells_x_) && cy < static_cast<double>(cells_y_))) {
    return std::numeric_limits<std::size_t>::max();
  }
  return static_cast<std::size_t>(cy) * cells_x_ + static_cast<std::size_t>(cx);
}

std::vector<PolytopeId> MapIndex::containing(const Eigen::Vector3d& x_world) const {
  std::vector<PolytopeId> found;
  const std::size_t cell = cell_of(x_world.x(), x_world.y());
  if (cell == std::numeric_limits<std::size_t>::max()) return found;
  for (std::size_t k = cell_begin_[cell]; k < cell_begin_[cell + 1]; ++k) {
    const MapPolytope& p = map_.polytopes[cell_polytopes_[k]];
    if (p.contains(x_world, kContainsTolerance)) found.push_back(p.id);
  }
  std::sort(found.begin(), found.end());
  return found;
}

FreePath MapIndex::path(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const std::vector<PolytopeId> start = containing(from), goal = containing(to);
  if (start.empty() || goal.empty()) {
    FreePath none;
    none.reason = start.empty() ? "the start point is outside every polytope"
                                : "the goal point is outside every polytope";
    if (start.empty() && goal.empty()) none.reason = "both points are outside every polytope";
    return none;
  }
  return search(from, start, to, goal);
}

FreePath MapIndex::path_between(PolytopeId i, PolytopeId j) const {
  if (component_[i] != component_[j]) {
    FreePath none;
    none.reason =
        "polytopes " + std::to_string(i) + " and " + std::to_string(j) + " are in different components";
    return none;
  }
  return search(map_.polytopes[i].interior_world, {i}, map_.polytopes[j].interior_world, {j});
}

}  // namespace topomap::mapping
