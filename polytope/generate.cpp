#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "polytope/box.hpp"
#include "polytope/chebyshev.hpp"
#include "polytope/convexify.hpp"
#include "polytope/pipeline.hpp"
#include "polytope/qhull_hull.hpp"
#include "polytope/redundancy.hpp"
#include "polytope/relax.hpp"
#include "polytope/sphere_flip.hpp"
#include "polytope/split.hpp"
#include "polytope/turn.hpp"
#include "polytope/verify_repair.hpp"

namespace topomap::polytope {

namespace {

/// Below this distance from the query (metres) to the nearest plane, the redundancy removal works about the
/// Chebyshev centre instead: the dual hull about a point nearly on a plane is ill-conditioned.
constexpr double kMinCentreDepth_m = 1e-3;
/// A kept plane within this of a box face (normal components, dimensionless; offset, metres) is that face.
constexpr double kSameAsBoxFace = 1e-9;
/// Slack (metres) on the bounding radius beyond which no point needs verifying (the vertices' rounding).
constexpr double kBoundingRadiusSlack_m = 1e-6;
/// Hull tolerance (metres, query frame) of the convexification's hull of the star polytope's vertices.
constexpr double kConvexifyHullTolerance_m = 1e-9;
/// Rounds of the relaxation, each against the points found inside after the last; the last takes every point.
constexpr int kRelaxRounds = 8;
/// The relaxation counts a point as kept out by a plane within this many verification tolerances: a point
/// on a plane (a flat cloud's coplanar points) is 3e-13 m inside it at the origin and 1.01e-9 m inside it
/// 1e6 m away, where the coordinates' rounding moves it (GenerateStress, seed 938); a plane through a flat
/// cloud's binding point there is tilted by that rounding, and the cloud's points 10 m along it come up to
/// 1.02e-8 m inside (soak seeds 11288, 21602: 10 tolerances gave 354.97 against 348.28 m^3 and 311.05
/// against 308.64). Counted out either way, it decides the same moves; the verification's repair then moves
/// a plane by at most this much, and a point found inside by at most this much starts no other round.
constexpr double kRelaxToleranceFactor = 100.0;
/// The turning clips a region per plane by every other plane, so its cost grows as the planes squared: above
/// this many it is skipped (the sphere's 70 planes: 2.1 ms instead of 0.68, for 1944.8 instead of 1914.2
/// m^3).
constexpr std::size_t kMaxTurnPlanes = 32;
/// A plane is split into at most this many tangent planes.
constexpr std::size_t kMaxSplitPlanes = 8;

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point& since) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - since).count();
  since = now;
  return ms;
}

void check_arguments(const Eigen::Vector3d& query, const Options& options) {
  validate_options(options);
  if (!query.allFinite()) throw std::invalid_argument("polytope: the query point is not finite");
  const double depth = depth_in_box(options.box, query);
  if (!(depth > options.margin)) {
    std::ostringstream msg;
    msg << "polytope: the query (" << query.x() << ", " << query.y() << ", " << query.z() << ") is ";
    if (depth < 0.0)
      msg << "outside the box by " << -depth << " m";
    else
      msg << depth << " m inside the box, not more than the margin " << options.margin << " m";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

void PolytopeGenerator::reduce(Planes& planes, Polytope& out) {
  ++out.counts.redundancy_passes;
  double min_depth = std::numeric_limits<double>::infinity();
  for (const Plane& p : planes) min_depth = std::min(min_depth, p.offset);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the query, unless it is too close to a plane
  if (min_depth < kMinCentreDepth_m) centre = chebyshev_ball(planes).centre;
  // Every point is verified against the kept planes (reduce_and_verify, or large mode's check of its result):
  // the check need not hold dropped point planes.
  std::string why;
  const bool bounded =
      remove_redundant(planes, centre, aux_hull_, reduced_, CheckScope::kKeptAndBoxPlanes, &why);
  out.counts.qhull_hulls += aux_hull_.from_qhull() ? 1 : 0;
  if (!bounded)
    throw std::logic_error("polytope: redundancy removal found no bounded polytope (" + why + ")");
  Planes box_faces;
  for (const Plane& q : planes)
    if (q.source.kind == PlaneSource::Kind::box) box_faces.push_back(q);
  for (Plane& p : reduced_.kept) {
    if (p.source.kind == PlaneSource::Kind::box) continue;
    for (const Plane& q : box_faces)  // a plane that coincides with a box face is that face
      if ((q.n - p.n).norm() < kSameAsBoxFace && std::abs(q.offset - p.offset) < kSameAsBoxFace) p = q;
  }
}

void PolytopeGenerator::reduce_and_verify(Planes& planes, const Options& options, Polytope& out,
                                          std::size_t max_violators) {
  reduce(planes, out);
  verify_reduced(options, max_violators);
}

Planes PolytopeGenerator::reduce_verify_repair(Planes planes, const Options& options, Polytope& out) {
  reduce_and_verify(planes, options, out);
  return repair_until_free(options, out);
}

Planes PolytopeGenerator::repair_until_free(const Options& options, Polytope& out) {
  for (int pass = 1; pass <= 16; ++pass) {
    if (violators_.empty()) return reduced_.kept;
    if (pass == 16) break;
    Planes planes = reduced_.kept;
    out.counts.repaired_violations += violators_.size();
    out.counts.repair_planes += static_cast<std::size_t>(
        repair(planes, local_, refs_, violators_, options.margin, options.verify_tolerance));
    reduce_and_verify(planes, options, out);
  }
  throw std::logic_error("polytope: verify-and-repair did not converge");
}

bool PolytopeGenerator::add_new_relax_points(double shallow) {
  relax_in_.assign(n_real_, 0);
  for (int i : relax_points_) relax_in_[static_cast<std::size_t>(i)] = 1;
  bool any_new = false;
  for (int i : violators_) {
    if (static_cast<std::size_t>(i) >= n_real_ || relax_in_[static_cast<std::size_t>(i)]) continue;
    if (-outermost(reduced_.kept, local_[static_cast<std::size_t>(i)]).first <= shallow) continue;
    relax_in_[static_cast<std::size_t>(i)] = 1;
    relax_points_.push_back(i);
    any_new = true;
  }
  return any_new;
}

Planes PolytopeGenerator::relax_start(const Planes& kept, const Eigen::Vector3d& query,
                                      const Options& options, const Polytope& out) {
  Planes start = kept;
  // The box bounds whatever moves out (the redundancy removal dropped the box faces that others hid).
  for (int face = 0; face < 6; ++face) start.push_back(box_plane(options.box, query, face));
  // The planes move against the star polytope's input vertices first (the box points are not obstacles):
  // the points behind them matter only where a moved plane passes in front of them. The verification finds
  // those; they join the points and the relaxation starts again from `start`, until nothing is inside. The
  // last round takes every point. On dense clouds: against the cells' nearest points, each standing for the
  // points behind it, which the verification and repair then take care of.
  relax_points_.clear();
  if (out.counts.star_cells > 0) {
    for (int i : hull_input_)
      if (static_cast<std::size_t>(i) < n_real_) relax_points_.push_back(i);
  } else {
    relax_points_ = star_points_;
  }
  return start;
}

int PolytopeGenerator::relax_round(const Planes& start, const Options& options, Polytope& out) {
  Planes planes = start;
  turned_ = 0, split_ = 0;
  const int moved =
      relax_planes(planes, local_, refs_, relax_points_, kRelaxToleranceFactor * options.verify_tolerance);
  if (moved == 0) return 0;
  ++out.counts.relax_rounds;
  reduce(planes, out);
  if ((options.turn || options.split) && reduced_.kept.size() <= kMaxTurnPlanes)
    turn_round(start, options, out);
  return moved;
}

void PolytopeGenerator::turn_round(const Planes& start, const Options& options, Polytope& out) {
  const double tolerance = kRelaxToleranceFactor * options.verify_tolerance;
  Planes planes = reduced_.kept;
  // The box bounds what turns (the redundancy removal dropped the faces that others hid); start ends with it.
  for (auto box = start.end() - 6; box != start.end(); ++box) {
    const bool kept = std::any_of(planes.begin(), planes.end(), [&](const Plane& p) {
      return p.source.kind == PlaneSource::Kind::box && p.source.box_face == box->source.box_face;
    });
    if (!kept) planes.push_back(*box);
  }
  turned_ = options.turn ? turn_planes(planes, local_, refs_, relax_points_, tolerance, options.margin) : 0;
  split_ = 0;
  if (options.split) {
    // The ellipsoid of the polytope as the moves left it (reduced_), inside the planes before the turns.
    const Ellipsoid ellipsoid = inertia_ellipsoid(reduced_.kept, reduced_.vertices, reduced_.faces);
    split_ = split_planes(planes, local_, refs_, relax_points_, ellipsoid, tolerance, options.margin,
                          kMaxSplitPlanes);
  }
  if (turned_ + split_ == 0) return;
  relax_planes(planes, local_, refs_, relax_points_, tolerance);
  reduce(planes, out);
}

void PolytopeGenerator::verify_reduced(const Options& options, std::size_t max_violators) {
  double bounding_radius = 0.0;  // the polytope is the hull of its vertices: nothing beyond is inside
  for (const Eigen::Vector3d& v : reduced_.vertices) bounding_radius = std::max(bounding_radius, v.norm());
  find_violators(reduced_.kept, &reduced_.faces, local_, n_real_, options.verify_tolerance, violators_,
                 bounding_radius + kBoundingRadiusSlack_m, max_violators);
}

Planes PolytopeGenerator::relax(Planes kept, const Eigen::Vector3d& query, const Options& options,
                                Polytope& out) {
  const Planes start = relax_start(kept, query, options, out);
  for (int round = 0; round < kRelaxRounds; ++round) {
    if (round + 1 == kRelaxRounds) {
      relax_points_.resize(n_real_);
      std::iota(relax_points_.begin(), relax_points_.end(), 0);
    }
    const int moved = relax_round(start, options, out);
    if (moved == 0) return round == 0 ? kept : reduce_verify_repair(std::move(kept), options, out);
    verify_reduced(options);
    const bool last = violators_.empty() || out.counts.star_cells > 0 ||
                      !add_new_relax_points(kRelaxToleranceFactor * options.verify_tolerance);
    if (!last) continue;
    out.counts.relaxed_planes += static_cast<std::size_t>(moved);
    out.counts.turned_planes += static_cast<std::size_t>(turned_);
    out.counts.split_planes += static_cast<std::size_t>(split_);
    if (violators_.empty()) return reduced_.kept;
    // Points the relaxation counted as outside, within its tolerance, and the verification finds inside
    // need no other round: the repair moves a plane by at most that tolerance. On dense clouds the points
    // behind the cells' nearest are repaired too: another round costs a pass over every point and gained
    // nothing (the confined lanes: 1-2 more rounds, 0.7-1.1 % less volume).
    return repair_until_free(options, out);
  }
  throw std::logic_error("polytope: the relaxation against every point left a point inside");
}

Planes PolytopeGenerator::relax_and_enlarge(Planes kept, const Eigen::Vector3d& query, const Options& options,
                                            Polytope& out) {
  auto t = Clock::now();
  ReducedPolytope convexified = reduced_, relaxed;
  if (out.counts.star_cells == 0) {  // the relaxed polytope, verified, is a candidate
    relax(kept, query, options, out);
    relaxed = std::move(reduced_);
    reduced_ = std::move(convexified);
    out.timings.relax_ms = elapsed_ms(t);
    Planes result = enlarge(query, options, out, &relaxed);
    out.timings.enlarge_ms = elapsed_ms(t);
    return result;
  }
  // On dense clouds the relaxed polytope is its one round repaired, and the repair only shrinks: the round's
  // volume bounds it, and it need be verified only when that exceeds the rounds' result (a pass over every
  // point and the repairs, 0.3-1.7 ms on the 58k-point confined lanes, where it never did).
  const Planes start = relax_start(kept, query, options, out);
  const int moved_planes = relax_round(start, options, out);
  const bool moved = moved_planes > 0;
  out.counts.relaxed_planes += static_cast<std::size_t>(moved_planes);
  out.counts.turned_planes += static_cast<std::size_t>(turned_);
  out.counts.split_planes += static_cast<std::size_t>(split_);
  if (moved) relaxed = std::move(reduced_);
  reduced_ = std::move(convexified);
  out.timings.relax_ms = elapsed_ms(t);
  Planes result = enlarge(query, options, out);
  out.timings.enlarge_ms = elapsed_ms(t);
  if (!moved || relaxed.volume_m3 <= reduced_.volume_m3) return result;
  ReducedPolytope best = std::move(reduced_);
  reduced_ = std::move(relaxed);
  verify_reduced(options);
  Planes repaired = repair_until_free(options, out);
  if (reduced_.volume_m3 > best.volume_m3)
    result = std::move(repaired);
  else
    reduced_ = std::move(best);
  out.timings.relax_ms += elapsed_ms(t);
  return result;
}

void PolytopeGenerator::finish(const Planes& planes, const Eigen::Vector3d& query, Polytope& out) {
  const auto m = static_cast<Eigen::Index>(planes.size());
  out.query = query;
  out.A.resize(m, 3);
  out.b.resize(m);
  out.plane_sources.clear();
  out.query_depth = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < m; ++i) {
    out.A.row(i) = planes[i].n.transpose();
    out.b[i] = planes[i].offset + planes[i].n.dot(query);
    out.plane_sources.push_back(planes[i].source);
    out.query_depth = std::min(out.query_depth, planes[i].offset);
  }
  out.vertices.clear();
  for (const auto& v : reduced_.vertices) out.vertices.push_back(v + query);
  const ChebyshevBall ball = chebyshev_ball(planes);
  out.interior_point = ball.centre + query;
  out.interior_depth = ball.radius;
  out.faces = reduced_.faces;  // ordered by the halfspace intersection
  out.volume_m3 = reduced_.volume_m3;
}

Polytope PolytopeGenerator::run(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& query,
                                const Options& options) {
  check_arguments(query, options);
  Polytope out;
  out.counts.input_points = points.size();
  const auto start = Clock::now();
  auto t = start;
  crop(points, query, options, out);
  out.timings.crop_ms = elapsed_ms(t);
  star_polytope(options, out);
  out.timings.hull_ms = elapsed_ms(t) - out.timings.flip_ms;
  Planes planes = convexify(star_local_, out.star_vertices, kConvexifyHullTolerance_m, aux_hull_);
  out.counts.qhull_hulls += aux_hull_.from_qhull() ? 1 : 0;
  std::size_t n_kept = 0;
  for (Plane& p : planes) {
    // A plane made of box points only separates no input point: the box planes bound that side (box points
    // hidden by other box points would otherwise cut the box's corners). The verification catches the rest.
    bool virtual_only = p.source.offset_ref.kind == PointRef::Kind::box;
    for (const PointRef& r : p.source.normal_refs)
      virtual_only = virtual_only && r.kind == PointRef::Kind::box;
    if (virtual_only) continue;
    if (p.offset < options.margin) p.offset = options.margin, p.source.offset_at_margin = true;
    planes[n_kept++] = p;
  }
  planes.resize(n_kept);
  for (int face = 0; face < 6; ++face) planes.push_back(box_plane(options.box, query, face));
  out.timings.convexify_ms = elapsed_ms(t);
  Planes kept = reduce_verify_repair(std::move(planes), options, out);
  out.timings.reduce_verify_repair_ms = elapsed_ms(t);
  if (options.mode == Mode::large && options.relax) {
    kept = relax_and_enlarge(std::move(kept), query, options, out);
    t = Clock::now();
  } else if (options.mode == Mode::large) {
    kept = enlarge(query, options, out);
    out.timings.enlarge_ms = elapsed_ms(t);
  } else if (options.relax) {
    kept = relax(std::move(kept), query, options, out);
    out.timings.relax_ms = elapsed_ms(t);
  }
  finish(kept, query, out);
  out.timings.finish_ms = elapsed_ms(t);
  out.timings.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return out;
}

Polytope generate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& query,
                  const Options& options) {
  thread_local PolytopeGenerator generator;
  return generator.run(points, query, options);
}

}  // namespace topomap::polytope
