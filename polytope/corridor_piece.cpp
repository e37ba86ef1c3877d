// One corridor polytope: the points of the local box around the seed, polytope::generate, then the planes
// moved inwards by the robot margin.
#include "polytope/corridor_piece.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include "polytope/box.hpp"
#include "polytope/deepest_point.hpp"
#include "polytope/redundancy.hpp"

namespace topomap::polytope::detail {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

/// How far inside its (shrunk) polytope a seed is asked to be, metres: enough for the path to make
/// progress from it, small against any robot or obstacle spacing. Less when the room is smaller.
constexpr double kSeedDepth = 0.01;
/// Large mode's rounds for a corridor polytope. A corridor's polytope has to hold its stretch of the path;
/// more rounds move the ellipsoid towards the widest free space, away from the path, and the seeding then
/// makes more polytopes for the same path (benchmark maps 1, 3 and 5: 5 rounds made 135 for 97 kept).
constexpr int kCorridorLargeIterations = 3;

std::string num(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string xyz_text(const Eigen::Vector3d& p) {
  char text[120];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", p.x(), p.y(), p.z());
  return text;
}

void add_stages(const Timings& t, Timings& sum) {
  sum.crop_ms += t.crop_ms;
  sum.flip_ms += t.flip_ms;
  sum.hull_ms += t.hull_ms;
  sum.convexify_ms += t.convexify_ms;
  sum.reduce_verify_repair_ms += t.reduce_verify_repair_ms;
  sum.relax_ms += t.relax_ms;
  sum.enlarge_ms += t.enlarge_ms;
  sum.finish_ms += t.finish_ms;
  sum.total_ms += t.total_ms;
}

}  // namespace

std::string waypoint_name(const Polyline& path, std::size_t k) {
  return "waypoint " + std::to_string(k) + " " + xyz_text(path.waypoint(k));
}

bool shrink_polytope(Polytope& p, double margin, const Eigen::Vector3d& seed, ConvexHull3& hull) {
  Planes planes;  // in the seed's frame: better conditioned than world coordinates
  for (Eigen::Index i = 0; i < p.A.rows(); ++i) {
    Plane q;
    q.n = p.A.row(i).transpose();
    q.offset = p.b[i] - q.n.dot(seed) - margin;
    q.source = p.plane_sources[static_cast<std::size_t>(i)];
    planes.push_back(q);
  }
  DeepestPointLp lp;
  const DeepestPoint deepest = lp.solve(planes);
  if (!deepest.solved || !(deepest.depth > 0.0)) return false;
  ReducedPolytope reduced;
  if (!remove_redundant(planes, deepest.point, hull, reduced)) return false;
  const auto m = static_cast<Eigen::Index>(reduced.kept.size());
  p.A.resize(m, 3);
  p.b.resize(m);
  p.plane_sources.clear();
  p.query_depth = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < m; ++i) {
    const Plane& q = reduced.kept[static_cast<std::size_t>(i)];
    p.A.row(i) = q.n.transpose();
    p.b[i] = q.offset + q.n.dot(seed);
    p.plane_sources.push_back(q.source);
    p.query_depth = std::min(p.query_depth, q.offset);
  }
  if (!(p.query_depth > 0.0)) return false;
  p.vertices.clear();
  for (const Eigen::Vector3d& v : reduced.vertices) p.vertices.push_back(v + seed);
  p.faces = std::move(reduced.faces);  // ordered by the halfspace intersection
  p.volume_m3 = reduced.volume_m3;
  p.interior_point = deepest.point + seed;
  p.interior_depth = deepest.depth;
  return true;
}

bool PieceMaker::make(double s, CorridorPiece& piece, std::string& why) {
  const Eigen::Vector3d seed = path_.point_at(s);
  Options options;
  options.mode = options_.mode;
  options.large_iterations = kCorridorLargeIterations;
  options.star_cells = options_.star_cells;
  options.relax = options_.relax;
  // A turned plane cuts part of the polytope before it: a piece keeps its relaxed polytope, which holds the
  // convexified one around its seed.
  options.turn = false, options.split = false;
  options.box.min = (seed - options_.box_half).cwiseMax(grid_.extent().min);
  options.box.max = (seed + options_.box_half).cwiseMin(grid_.extent().max);
  auto t = Clock::now();
  grid_.crop(options.box, local_);
  timings_.crop_ms += ms_since(t);
  t = Clock::now();
  double clearance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : local_) clearance = std::min(clearance, (p - seed).squaredNorm());
  clearance = std::sqrt(clearance);
  const double room = std::min(clearance, depth_in_box(options.box, seed));
  const double margin = options_.margin;
  if (!(room > margin) || !(clearance > options.min_clearance)) {
    why = "it is " + num(room) + " m from " +
          (clearance <= room ? "the nearest point" : "the cloud's extent") + ", not more than the margin " +
          num(margin) + " m";
    timings_.generate_ms += ms_since(t);
    return false;
  }
  // Every plane at least this far from the seed, so that the seed stays strictly inside after the shrink.
  options.margin = margin + std::min(kSeedDepth, 0.5 * (room - margin));
  ++timings_.generated;
  try {
    piece.polytope = generate(local_, seed, options);
  } catch (const std::invalid_argument& e) {
    why = e.what();
    timings_.generate_ms += ms_since(t);
    return false;
  }
  add_stages(piece.polytope.timings, timings_.stages);
  bool ok = true;
  if (margin > 0.0) {
    const auto shrink_start = Clock::now();
    ok = shrink_polytope(piece.polytope, margin, seed, hull_);
    timings_.shrink_ms += ms_since(shrink_start);
  }
  if (ok) ok = piece.polytope.contains(seed) && piece.polytope.plane_count() > 0;
  if (!ok) why = "nothing is left around it after shrinking by the margin " + num(margin) + " m";
  piece.seed = seed;
  piece.seed_arc_m = s;
  if (ok) piece.covered_to_arc_m = exit_arc(path_, piece.polytope.A, piece.polytope.b, s);
  timings_.generate_ms += ms_since(t);
  return ok;
}

void validate_options(const CorridorOptions& options) {
  namespace lim = corridor_limits;
  const auto fail = [](const std::string& what) { throw std::invalid_argument("corridor: " + what); };
  for (int a = 0; a < 3; ++a)
    if (!(options.box_half[a] >= lim::min_box_half_m && options.box_half[a] <= lim::max_box_half_m))
      fail("box half extent " + num(options.box_half[a]) + " m is outside [" + num(lim::min_box_half_m) +
           ", " + num(lim::max_box_half_m) + "] m");
  if (!(options.margin >= 0.0 && options.margin <= lim::max_margin_m))
    fail("margin " + num(options.margin) + " m is outside [0, " + num(lim::max_margin_m) + "] m");
  if (!(options.min_overlap_depth > 0.0 && options.min_overlap_depth <= lim::max_min_overlap_m))
    fail("minimum overlap depth " + num(options.min_overlap_depth) + " m is outside (0, " +
         num(lim::max_min_overlap_m) + "] m");
  // What goes on into every polytope's Options is refused now, by generate()'s own check, not at a waypoint.
  Options each;
  each.mode = options.mode;
  each.star_cells = options.star_cells;
  topomap::polytope::validate_options(each);
}

void validate_input(const CloudGrid& grid, const std::vector<Eigen::Vector3d>& path,
                    const CorridorOptions& options) {
  namespace lim = corridor_limits;
  validate_options(options);
  const auto fail = [](const std::string& what, std::size_t k = CorridorError::kNoWaypoint) {
    if (k == CorridorError::kNoWaypoint) throw std::invalid_argument("corridor: " + what);
    throw CorridorError("corridor: " + what, k);
  };
  if (path.empty())
    throw CorridorError("corridor: the path is empty: expected at least 2 waypoints, one \"x y z\" a line");
  if (path.size() > lim::max_path_points)
    fail("the path has " + std::to_string(path.size()) + " waypoints, more than " +
         std::to_string(lim::max_path_points));
  const Polyline line(path.size() > 1 ? path : std::vector<Eigen::Vector3d>{path[0], path[0]});
  if (path.size() == 1)
    fail("the path is the single " + waypoint_name(line, 0) + ": expected at least 2 waypoints", 0);
  if (grid.empty())
    fail(
        "the cloud has no finite point: its extent is empty, so " + waypoint_name(line, 0) + " is outside it",
        0);
  const Box& extent = grid.extent();
  const double clearance = std::max(options.margin, Options{}.min_clearance);
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k].allFinite()) fail(waypoint_name(line, k) + " is not finite", k);
    const double depth = depth_in_box(extent, path[k]);
    if (!(depth > options.margin)) {
      fail(waypoint_name(line, k) + (depth < 0.0 ? " is outside" : " is not more than the margin inside") +
               " the cloud's extent " + xyz_text(extent.min) + " - " + xyz_text(extent.max) +
               (depth < 0.0 ? " by " + num(-depth) + " m" : " (" + num(depth) + " m)"),
           k);
    }
    Eigen::Vector3d nearest;
    const double d = grid.nearest_within(path[k], clearance, &nearest);
    if (d <= clearance)
      fail(waypoint_name(line, k) + " is " + num(d) + " m from the point " + xyz_text(nearest) +
               ", not more than the margin " + num(options.margin) + " m",
           k);
  }
}

}  // namespace topomap::polytope::detail
