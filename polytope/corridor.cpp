// The corridor along a leading path (paper Sec. V.B): a polytope at the start, and a new one wherever the
// path leaves the corridor, seeded on the path ahead of where it leaves (where a cheap test predicts the
// new polytope holds the exit), else at the exit or a little before it, when that overlaps too little;
// then an independent check that the union holds the whole path, patched where it does not.
#include "polytope/corridor.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "polytope/corridor_piece.hpp"
#include "polytope/deepest_point.hpp"

namespace topomap::polytope {

namespace {

using Clock = std::chrono::steady_clock;
using detail::Polyline;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

/// A new piece must carry the covered part of the path at least this far (metres), else it is no progress.
constexpr double kMinProgress = 1e-4;
/// Where the next seed goes, after the path left the last piece at arc length e (distances ahead of e
/// are fractions of the box's smaller horizontal half extent). First the furthest seeds ahead, at most
/// kMaxPredicted of them, that pass a cheap test for "its polytope will hold e": no cloud point in the
/// ball whose diameter is the segment from e to the seed (a point o outside that ball sees e and the seed
/// at an acute angle, so the plane through o facing the seed leaves e on the seed's side; a point inside
/// it is the usual reason a polytope seeded there cuts e off), and e inside the seed's local box. On the
/// benchmark maps the test holds for ~88% of the seeds that pass it against ~40% for those that fail
/// it, so each piece costs ~1.1 polytope generations instead of ~1.6 for a fixed try-far-first list.
/// Then the unconditional fallbacks: a little ahead of e (kAhead), at e, and back towards the last seed
/// (kBackoff, fractions of the way back), as long as the overlap is shallower than asked.
constexpr double kPredicted[] = {1.0, 0.875, 0.75, 0.625, 0.5, 0.375};
constexpr int kMaxPredicted = 2;
constexpr double kAhead[] = {0.25};
constexpr double kBackoff[] = {0.0, 0.25, 0.5, 0.75};
/// The predicted seed's box must hold e this much deeper than the margin, metres (else e is cut off).
constexpr double kBoxSlack = 0.05;
/// Gaps the coverage check may patch before the corridor is an error.
constexpr int kMaxRepairs = 100;

std::string at_arc(const Polyline& path, double s) {
  const std::size_t k = path.segment_at(s);
  const Eigen::Vector3d p = path.point_at(s);
  char where[160];
  std::snprintf(where, sizeof where, " at (%.6g, %.6g, %.6g), %.6g m along the path", p.x(), p.y(), p.z(), s);
  return "the path between " + detail::waypoint_name(path, k) + " and " + detail::waypoint_name(path, k + 1) +
         " cannot be covered" + where;
}

/// Why no piece carries the path on from arc length s: the nearest point of the cloud within the margin
/// to the path in the next 0.2 m (sampled every 5 mm), when there is one.
std::string blocked_by(const detail::CloudGrid& grid, const Polyline& path, double s, double margin) {
  for (double t = s; t <= std::min(s + 0.2, path.length()); t += 0.005) {
    Eigen::Vector3d nearest;
    const Eigen::Vector3d x = path.point_at(t);
    const double d = grid.nearest_within(x, margin, &nearest);
    if (d <= margin) {
      char text[240];
      std::snprintf(
          text, sizeof text,
          "the path passes %.6g m from the point (%.6g, %.6g, %.6g) at %.6g m along it, not more than "
          "the margin %.6g m",
          d, nearest.x(), nearest.y(), nearest.z(), t, margin);
      return text;
    }
  }
  return "no seed gave a polytope that carries the path further";
}

/// The seeds to try after the path left `last`, in order (see kPredicted).
std::vector<double> next_seeds(const CorridorPiece& last, const Polyline& path,
                               const CorridorOptions& options, const detail::CloudGrid& grid) {
  const double exit = last.covered_to_arc_m;
  const double ahead = std::min(options.box_half.x(), options.box_half.y());
  const Eigen::Vector3d e = path.point_at(exit);
  std::vector<double> seeds;
  for (const double f : kPredicted) {
    // Near the end, the path's end itself: a piece there finishes the corridor.
    const double s = std::min(exit + f * ahead, path.length());
    if (static_cast<int>(seeds.size()) == kMaxPredicted) break;
    if (!seeds.empty() && seeds.back() == s) continue;
    if (s > exit && detail::likely_holds(grid, e, path.point_at(s), options)) seeds.push_back(s);
  }
  for (const double f : kAhead)
    if (exit + f * ahead < path.length()) seeds.push_back(exit + f * ahead);
  for (const double f : kBackoff) seeds.push_back(exit - f * (exit - last.seed_arc_m));
  return seeds;
}

/// The next piece after `last`, or an exception naming the place when none fits.
CorridorPiece next_piece(const CorridorPiece& last, detail::PieceMaker& maker, const Polyline& path,
                         const CorridorOptions& options, DeepestPointLp& lp, const detail::CloudGrid& grid) {
  const double exit = last.covered_to_arc_m;
  CorridorPiece best, candidate;
  double best_depth = 0.0;
  std::string why;
  for (const double s : next_seeds(last, path, options, grid)) {
    std::string reason;
    if (!maker.make(s, candidate, reason)) {
      if (s == exit) why = reason;
      continue;
    }
    if (s > exit) {  // the piece must hold the path from the exit to its seed, and on
      const double reach = detail::exit_arc(path, candidate.polytope.A, candidate.polytope.b, exit);
      if (!(reach >= candidate.covered_to_arc_m)) continue;
    }
    if (!(candidate.covered_to_arc_m > exit + kMinProgress)) continue;
    const auto lp_start = Clock::now();
    const double depth =
        lp.solve(last.polytope.A, last.polytope.b, candidate.polytope.A, candidate.polytope.b).depth;
    maker.timings().overlap_ms += ms_since(lp_start);
    if (depth >= options.min_overlap_depth) return candidate;
    if (depth > best_depth) best_depth = depth, best = candidate;
  }
  if (best_depth > 0.0) return best;
  if (why.empty()) why = blocked_by(grid, path, exit, std::max(options.margin, Options{}.min_clearance));
  throw CorridorError("corridor: " + at_arc(path, exit) + ": " + why, path.segment_at(exit));
}

void finish(Corridor& c) {
  DeepestPointLp lp;
  c.min_overlap_depth = c.pieces.size() > 1 ? std::numeric_limits<double>::infinity() : 0.0;
  c.planes = 0;
  c.volume_m3 = 0.0;
  for (std::size_t k = 0; k < c.pieces.size(); ++k) {
    CorridorPiece& p = c.pieces[k];
    c.planes += p.polytope.plane_count();
    c.volume_m3 += p.polytope.volume();
    if (k + 1 == c.pieces.size()) continue;
    const Polytope& q = c.pieces[k + 1].polytope;
    const DeepestPoint d = lp.solve(p.polytope.A, p.polytope.b, q.A, q.b);
    p.overlap_point = d.point;
    p.overlap_depth = d.solved ? d.depth : -std::numeric_limits<double>::infinity();
    c.min_overlap_depth = std::min(c.min_overlap_depth, p.overlap_depth);
  }
}

}  // namespace

namespace detail {

bool likely_holds(const CloudGrid& grid, const Eigen::Vector3d& exit, const Eigen::Vector3d& seed,
                  const CorridorOptions& options) {
  if (!(((seed - exit).cwiseAbs() - options.box_half).maxCoeff() < -options.margin - kBoxSlack)) return false;
  const double r = 0.5 * (seed - exit).norm();
  return grid.nearest_within(0.5 * (seed + exit), r) > r;
}

}  // namespace detail

void validate_corridor_input(const std::vector<Eigen::Vector3d>& cloud,
                             const std::vector<Eigen::Vector3d>& path, const CorridorOptions& options) {
  detail::validate_options(options);
  detail::CloudGrid grid;
  grid.build(cloud, 1.0);
  detail::validate_input(grid, path, options);
}

Corridor corridor(const std::vector<Eigen::Vector3d>& cloud, const std::vector<Eigen::Vector3d>& path,
                  const CorridorOptions& options) {
  const auto start = Clock::now();
  Corridor c;
  detail::validate_options(options);  // before the grid, whose cells follow the box
  // Cells about the box's smallest half extent: a crop visits ~3 x 3 x 3 cells' worth of points or so.
  detail::CloudGrid grid;
  grid.build(cloud, std::max(options.box_half.minCoeff(), corridor_limits::min_box_half_m));
  c.cloud_points = grid.size();
  detail::validate_input(grid, path, options);
  c.timings.index_ms = ms_since(start);
  const Polyline line(path);
  detail::PieceMaker maker(grid, line, options, c.timings);
  DeepestPointLp lp;
  CorridorPiece first;
  std::string why;
  if (!maker.make(0.0, first, why))
    throw CorridorError("corridor: no polytope fits at " + detail::waypoint_name(line, 0) + ": " + why, 0);
  c.pieces.push_back(std::move(first));
  // Bounds the loop: each piece carries the path kMinProgress further, and far more are never needed.
  const std::size_t max_pieces = 10000 + 100 * path.size();
  while (c.pieces.back().covered_to_arc_m < line.length()) {
    if (c.pieces.size() >= max_pieces)
      throw CorridorError("corridor: " + at_arc(line, c.pieces.back().covered_to_arc_m) + ": more than " +
                              std::to_string(max_pieces) + " polytopes",
                          line.segment_at(c.pieces.back().covered_to_arc_m));
    c.pieces.push_back(next_piece(c.pieces.back(), maker, line, options, lp, grid));
  }
  const auto check_start = Clock::now();
  for (int repair = 0;; ++repair) {
    const auto [from, to] = detail::first_gap(line, c.pieces);
    if (from > to) break;
    const double s = 0.5 * (from + to);
    if (repair == kMaxRepairs || !maker.make(s, first, why))
      throw CorridorError(
          "corridor: " + at_arc(line, s) + ": " + (repair == kMaxRepairs ? "too many gaps" : why),
          line.segment_at(s));
    const auto after = std::find_if(c.pieces.begin(), c.pieces.end(),
                                    [s](const CorridorPiece& p) { return p.seed_arc_m > s; });
    c.pieces.insert(after, first);
    ++c.repairs;
  }
  c.path_covered = true;  // first_gap found none
  finish(c);
  c.timings.check_ms = ms_since(check_start);
  c.timings.total_ms = ms_since(start);
  return c;
}

}  // namespace topomap::polytope
