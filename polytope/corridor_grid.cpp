#include "polytope/corridor_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace topomap::polytope::detail {

namespace {
/// Upper bound on the number of cells: 4 Mi cells of 4 bytes each (16 MB of offsets) at most.
constexpr double kMaxCells = 4.0 * 1024 * 1024;
/// A flat or single-point cloud's extent is taken as at least this along each axis (metres).
constexpr double kMinExtent_m = 1e-9;
}  // namespace

void CloudGrid::build(const std::vector<Eigen::Vector3d>& points, double cell_m) {
  sorted_.clear();
  extent_.min.setConstant(std::numeric_limits<double>::infinity());
  extent_.max.setConstant(-std::numeric_limits<double>::infinity());
  std::size_t finite = 0;
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) continue;
    ++finite;
    extent_.min = extent_.min.cwiseMin(p);
    extent_.max = extent_.max.cwiseMax(p);
  }
  if (finite == 0) {
    cell_begin_.assign(2, 0);
    cells_ = Eigen::Array3i::Ones();
    return;
  }
  const Eigen::Array3d size = (extent_.max - extent_.min).array().max(kMinExtent_m);
  cell_ = std::max(cell_m, std::cbrt(size.prod() / kMaxCells));
  // Each axis also bounded by kMaxCells^(1/2) so a thin, long cloud cannot overflow the product.
  for (int a = 0; a < 3; ++a) {
    cell_ = std::max(cell_, size[a] / 2048.0);
    cells_[a] = static_cast<int>(std::floor(size[a] / cell_)) + 1;
  }
  const std::size_t n_cells = static_cast<std::size_t>(cells_.prod());
  // Scalar arithmetic on purpose: this loop runs over every point of the cloud, once per corridor.
  const double inv = 1.0 / cell_, x0 = extent_.min.x(), y0 = extent_.min.y(), z0 = extent_.min.z();
  const int nx = cells_[0], ny = cells_[1], nz = cells_[2];
  const auto axis = [inv](double v, double v0, int n) {
    return std::min(static_cast<int>((v - v0) * inv), n - 1);
  };
  std::vector<std::uint32_t> cell_of(points.size());
  cell_begin_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    if (!p.allFinite()) {
      cell_of[i] = static_cast<std::uint32_t>(n_cells);  // no cell
      continue;
    }
    const int c = (axis(p.z(), z0, nz) * ny + axis(p.y(), y0, ny)) * nx + axis(p.x(), x0, nx);
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++cell_begin_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_begin_[c + 1] += cell_begin_[c];
  std::vector<std::uint32_t> next(cell_begin_.begin(), cell_begin_.end() - 1);
  sorted_.resize(finite);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (cell_of[i] < n_cells) sorted_[next[cell_of[i]]++] = points[i];
}

bool CloudGrid::cell_range(const Eigen::Vector3d& min, const Eigen::Vector3d& max, Eigen::Array3i& lo,
                           Eigen::Array3i& hi) const {
  if (empty()) return false;
  if ((max.array() < extent_.min.array()).any() || (min.array() > extent_.max.array()).any()) return false;
  const Eigen::Array3d a = ((min - extent_.min).array() / cell_).floor().max(0.0);
  const Eigen::Array3d b = ((max - extent_.min).array() / cell_).floor().min((cells_ - 1).cast<double>());
  lo = a.cast<int>();
  hi = b.cast<int>();
  return true;
}

template <class Visit>
void CloudGrid::for_each_candidate(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                                   Visit&& visit) const {
  Eigen::Array3i lo, hi;
  if (!cell_range(min, max, lo, hi)) return;
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y) {
      const std::size_t row = static_cast<std::size_t>((z * cells_[1] + y) * cells_[0]);
      const std::uint32_t begin = cell_begin_[row + static_cast<std::size_t>(lo[0])];
      const std::uint32_t end = cell_begin_[row + static_cast<std::size_t>(hi[0]) + 1];
      for (std::uint32_t i = begin; i < end; ++i) visit(sorted_[i]);
    }
}

void CloudGrid::crop(const Box& box, std::vector<Eigen::Vector3d>& out) const {
  out.clear();
  for_each_candidate(box.min, box.max, [&](const Eigen::Vector3d& p) {
    if ((p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all()) out.push_back(p);
  });
}

double CloudGrid::nearest_within(const Eigen::Vector3d& x, double radius, Eigen::Vector3d* nearest) const {
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
  for_each_candidate(x - r, x + r, [&](const Eigen::Vector3d& p) {
    const double d = (p - x).norm();
    if (d <= radius && d < best) {
      best = d;
      if (nearest) *nearest = p;
    }
  });
  return best;
}

}  // namespace topomap::polytope::detail
