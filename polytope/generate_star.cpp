// Stages of generate() before the convexification: crop, box virtual points, flip, hull, star polytope.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "polytope/box.hpp"
#include "polytope/hull_prefilter.hpp"
#include "polytope/pipeline.hpp"
#include "polytope/qhull_hull.hpp"
#include "polytope/sphere_flip.hpp"

namespace topomap::polytope {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

void PolytopeGenerator::crop(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& query,
                             const Options& options, Polytope& out) {
  local_.clear();
  refs_.clear();
  const Box& box = options.box;
  const double clearance = std::max(options.margin, options.min_clearance);
  double nearest = std::numeric_limits<double>::infinity();
  std::size_t nearest_index = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    if (!p.allFinite()) {
      ++out.counts.dropped_nonfinite;
      continue;
    }
    if ((p.array() < box.min.array()).any() || (p.array() > box.max.array()).any()) {
      ++out.counts.outside_box;
      continue;
    }
    local_.push_back(p - query);
    refs_.push_back({PointRef::Kind::input, static_cast<std::uint32_t>(i)});
    const double d = local_.back().norm();
    if (d < nearest) nearest = d, nearest_index = i;
  }
  if (nearest <= clearance) {
    std::ostringstream msg;
    msg << "polytope: input point " << nearest_index << " is " << nearest
        << " m from the query, not more than " << clearance << " m (margin " << options.margin << ")";
    throw std::invalid_argument(msg.str());
  }
  n_real_ = local_.size();
  out.box_points = box_surface_points(box, options.box_face_samples);
  for (std::size_t k = 0; k < out.box_points.size(); ++k) {
    local_.push_back(out.box_points[k] - query);
    refs_.push_back({PointRef::Kind::box, static_cast<std::uint32_t>(k)});
  }
}

void PolytopeGenerator::star_polytope(const Options& options, Polytope& out) {
  double farthest = 0.0;
  for (const auto& p : local_) farthest = std::max(farthest, p.norm());
  out.radius = options.radius > 0.0 ? options.radius : options.radius_factor * farthest;
  if (!(out.radius > 0.5 * farthest))
    throw std::invalid_argument("polytope: the flip radius must exceed half the largest distance in the box");
  const auto flip_start = Clock::now();
  sphere_flip(local_, out.radius, flipped_);
  out.timings.flip_ms = std::chrono::duration<double, std::milli>(Clock::now() - flip_start).count();
  triangles_.clear();
  bool ok = false;
  if (options.hull == HullBackend::qhull) {
    ok = qhull_triangles(flipped_, triangles_);
  } else {
    hull_candidates(flipped_, options.hull_tolerance, aux_hull_, candidates_);
    candidate_points_.clear();
    for (int i : candidates_) candidate_points_.push_back(flipped_[i]);
    ok = hull_.compute(candidate_points_, options.hull_tolerance);
    for (const auto& c : hull_.triangles())
      triangles_.push_back({candidates_[c[0]], candidates_[c[1]], candidates_[c[2]]});
  }
  if (!ok) throw std::logic_error("polytope: no 3D hull of the flipped points");
  // Hull vertices, by index, are the star polytope's vertices; its triangles are the hull's.
  star_index_.assign(local_.size(), -1);
  star_local_.clear();
  out.star_vertices.clear();
  out.star_triangles.clear();
  for (auto triangle : triangles_) {
    for (int& v : triangle) {
      if (star_index_[v] < 0) {
        star_index_[v] = static_cast<int>(star_local_.size());
        star_local_.push_back(local_[v]);
        out.star_vertices.push_back(refs_[v]);
      }
      v = star_index_[v];
    }
    out.star_triangles.push_back(triangle);
  }
  out.counts.flipped_points = local_.size();
  out.counts.star_vertices = star_local_.size();
}

}  // namespace topomap::polytope
