// Stages of generate() before the convexification: crop, box virtual points, flip, hull, star polytope.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "polytope/box.hpp"
#include "polytope/direction_cells.hpp"
#include "polytope/pipeline.hpp"
#include "polytope/qhull_hull.hpp"
#include "polytope/seeded_hull.hpp"
#include "polytope/sphere_flip.hpp"

namespace topomap::polytope {

namespace {
using Clock = std::chrono::steady_clock;

/// Indices of the points of local[0, n_real) nearest to the origin in each cube-map direction cell
/// (g x g per face), in cell order (neighbouring directions together; no sort, which cost more than the
/// selection on a 25,000-point scan), followed by n_real .. local.size()-1 (the box points, all kept).
void nearest_per_cell(const std::vector<Eigen::Vector3d>& local, std::size_t n_real, int g,
                      std::vector<int>& nearest, std::vector<int>& kept) {
  std::vector<double> squared(static_cast<std::size_t>(6 * g * g), std::numeric_limits<double>::infinity());
  nearest.assign(squared.size(), -1);
  for (std::size_t i = 0; i < n_real; ++i) {  // no point is at the origin: crop refused that
    const int c = cube_cell(local[i], g);
    const double d = local[i].squaredNorm();
    const bool nearer = d < squared[c];  // selects, not branches: the comparison is unpredictable
    squared[c] = nearer ? d : squared[c];
    nearest[c] = nearer ? static_cast<int>(i) : nearest[c];
  }
  kept.clear();
  for (int i : nearest)
    if (i >= 0) kept.push_back(i);
  for (std::size_t i = n_real; i < local.size(); ++i) kept.push_back(static_cast<int>(i));
}

/// Large mode passes over every point once a round. Points in no spatial order (consecutive points farther
/// apart, on average, than this fraction of the largest distance; a scan's consecutive points are
/// centimetres apart) are put in cube-map cell order first: the room's large mode 5.4 -> 3.2 ms, the same
/// polytope (docs/benchmarks.md). Paper mode passes over them a few times only, and gains nothing.
constexpr double kIncoherentStep = 0.25;
/// Cells per cube face edge of that order, and the fewest points for which it is worth its pass (3,600
/// points in random order: no gain measured).
constexpr int kOrderCells = 16;
constexpr std::size_t kMinPointsToOrder = 10000;

/// Whether points[0, n) come in no spatial order: consecutive points farther apart on average than
/// kIncoherentStep times sqrt(farthest_squared).
bool in_no_order(const std::vector<Eigen::Vector3d>& points, std::size_t n, double farthest_squared) {
  double step_squared = 0.0;  // sum of squared distances between consecutive points, m^2
  for (std::size_t i = 1; i < n; ++i) step_squared += (points[i] - points[i - 1]).squaredNorm();
  return step_squared > kIncoherentStep * kIncoherentStep * farthest_squared * static_cast<double>(n);
}

/// Reorders points[0, n) and refs[0, n) by cube-map cell, stably (a counting sort). Every later pass over the
/// points (the hull's walks, the verification's previous-plane test, the cell selections) predicts its
/// branches on neighbouring directions; on points in random order each of them mispredicts instead.
void order_by_direction(std::vector<Eigen::Vector3d>& points, std::vector<PointRef>& refs, std::size_t n) {
  thread_local std::vector<int> cell, start;
  thread_local std::vector<Eigen::Vector3d> points_sorted;
  thread_local std::vector<PointRef> refs_sorted;
  cell.resize(n);
  start.assign(static_cast<std::size_t>(6 * kOrderCells * kOrderCells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[(cell[i] = cube_cell(points[i], kOrderCells)) + 1];
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  points_sorted.resize(n);
  refs_sorted.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = start[cell[i]]++;
    points_sorted[k] = points[i];
    refs_sorted[k] = refs[i];
  }
  std::copy(points_sorted.begin(), points_sorted.end(), points.begin());
  std::copy(refs_sorted.begin(), refs_sorted.end(), refs.begin());
}

}  // namespace

void PolytopeGenerator::crop(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& query,
                             const Options& options, Polytope& out) {
  // Sized for every point and trimmed after: the loop writes by index, without push_back's checks.
  local_.resize(points.size());
  refs_.resize(points.size());
  const Box& box = options.box;
  const double clearance = std::max(options.margin, options.min_clearance);
  double nearest_squared = std::numeric_limits<double>::infinity(), farthest_squared = 0.0;
  std::size_t nearest_index = 0, kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    // One test for both: a NaN fails every comparison, an infinity is outside any finite box.
    if (!(p.x() >= box.min.x() && p.x() <= box.max.x() && p.y() >= box.min.y() && p.y() <= box.max.y() &&
          p.z() >= box.min.z() && p.z() <= box.max.z())) {
      ++(p.allFinite() ? out.counts.outside_box : out.counts.dropped_nonfinite);
      continue;
    }
    const Eigen::Vector3d x = p - query;
    local_[kept] = x;
    refs_[kept] = {PointRef::Kind::input, static_cast<std::uint32_t>(i)};
    ++kept;
    const double d2 = x.squaredNorm();
    farthest_squared = std::max(farthest_squared, d2);
    if (d2 < nearest_squared) nearest_squared = d2, nearest_index = i;
  }
  local_.resize(kept);
  refs_.resize(kept);
  const double nearest = std::sqrt(nearest_squared);
  if (nearest <= clearance) {
    std::ostringstream msg;
    msg << "polytope: input point " << nearest_index << " is " << nearest
        << " m from the query, not more than " << clearance << " m (margin " << options.margin << ")";
    throw std::invalid_argument(msg.str());
  }
  n_real_ = local_.size();
  if (options.mode == Mode::large && n_real_ >= kMinPointsToOrder &&
      in_no_order(local_, n_real_, farthest_squared))
    order_by_direction(local_, refs_, n_real_);
  out.box_points = box_surface_points(box, options.box_face_samples);
  for (std::size_t k = 0; k < out.box_points.size(); ++k) {
    local_.push_back(out.box_points[k] - query);
    refs_.push_back({PointRef::Kind::box, static_cast<std::uint32_t>(k)});
    farthest_squared = std::max(farthest_squared, local_.back().squaredNorm());
  }
  farthest_ = std::sqrt(farthest_squared);
}

void PolytopeGenerator::star_polytope(const Options& options, Polytope& out) {
  const double farthest = farthest_;
  out.radius = options.radius > 0.0 ? options.radius : options.radius_factor * farthest;
  if (!(out.radius > 0.5 * farthest))
    throw std::invalid_argument("polytope: the flip radius must exceed half the largest distance in the box");
  const auto flip_start = Clock::now();
  const bool large = options.mode == Mode::large;
  const int cells = options.star_cells > 0                                    ? options.star_cells
                    : n_real_ > (large ? kDenseCloudPoints : kPaperCellsFrom) ? kDenseCells
                                                                              : 0;
  bool dense = false;
  if (cells > 0) {
    nearest_per_cell(local_, n_real_, cells, cell_nearest_, hull_input_);
    const std::size_t kept = hull_input_.size() - (local_.size() - n_real_);  // box points are all kept
    dense = options.star_cells > 0 || large || kept <= kPaperCellsKept * static_cast<double>(n_real_);
  }
  out.counts.star_cells = dense ? cells : 0;
  if (dense) {
    selected_.resize(hull_input_.size());
    for (std::size_t k = 0; k < hull_input_.size(); ++k) selected_[k] = local_[hull_input_[k]];
  }
  sphere_flip(dense ? selected_ : local_, out.radius, flipped_);
  out.timings.flip_ms = std::chrono::duration<double, std::milli>(Clock::now() - flip_start).count();
  triangles_.clear();
  bool ok = false;
  if (options.hull == HullBackend::qhull) {
    ok = qhull_triangles(flipped_, triangles_);
  } else {
    ok = seeded_hull(flipped_, options.hull_tolerance, aux_hull_, hull_);
    out.counts.qhull_hulls += hull_.from_qhull() ? 1 : 0;
    triangles_ = hull_.triangles();
  }
  if (!ok) throw std::logic_error("polytope: no 3D hull of the flipped points");
  // Hull vertices, by index, are the star polytope's vertices; its triangles are the hull's.
  star_index_.assign(local_.size(), -1);
  star_local_.clear();
  star_points_.clear();
  out.star_vertices.clear();
  out.star_triangles.clear();
  for (auto triangle : triangles_) {
    for (int& v : triangle) {
      if (dense) v = hull_input_[v];  // back to an index into local_
      if (star_index_[v] < 0) {
        star_index_[v] = static_cast<int>(star_local_.size());
        star_local_.push_back(local_[v]);
        if (static_cast<std::size_t>(v) < n_real_) star_points_.push_back(v);
        out.star_vertices.push_back(refs_[v]);
      }
      v = star_index_[v];
    }
    out.star_triangles.push_back(triangle);
  }
  out.counts.flipped_points = flipped_.size();
  out.counts.star_vertices = star_local_.size();
}

}  // namespace topomap::polytope
