// Large mode (docs/algorithm.md, "Large mode"): FIRI-like enlargement of the paper-mode polytope.
#include <algorithm>
#include <limits>

#include "polytope/box.hpp"
#include "polytope/enlarge.hpp"
#include "polytope/face_geometry.hpp"
#include "polytope/pipeline.hpp"
#include "polytope/verify_repair.hpp"

namespace topomap::polytope {

namespace {

/// Volume of the polytope of `planes` with `vertices` and `faces` (query frame); orders `faces`.
double volume_and_faces(const Planes& planes, const std::vector<Eigen::Vector3d>& vertices,
                        std::vector<std::vector<int>>& faces) {
  Polytope p;
  p.A.resize(static_cast<Eigen::Index>(planes.size()), 3);
  p.b.resize(static_cast<Eigen::Index>(planes.size()));
  for (std::size_t i = 0; i < planes.size(); ++i) {
    p.A.row(static_cast<Eigen::Index>(i)) = planes[i].n.transpose();
    p.b[static_cast<Eigen::Index>(i)] = planes[i].offset;
  }
  p.vertices = vertices;
  p.faces = faces;
  order_faces_and_volume(p, Eigen::Vector3d::Zero());
  faces = std::move(p.faces);
  return p.volume_m3;
}

}  // namespace

Planes PolytopeGenerator::enlarge(const Planes& paper, const Eigen::Vector3d& query, const Options& options,
                                  Polytope& out) {
  std::vector<std::vector<int>> faces = faces_local_, best_faces = faces_local_;
  Planes best = paper, current = paper;
  std::vector<Eigen::Vector3d> best_vertices = vertices_local_;
  double best_volume = volume_and_faces(paper, vertices_local_, faces);
  // Obstacles: the star vertices that are input points (the point-free star polytope's boundary); points
  // found inside a candidate join them, so the final polytope is checked against every point.
  std::vector<int> obstacles;
  for (std::size_t j = 0; j < n_real_; ++j)
    if (star_index_[j] >= 0) obstacles.push_back(static_cast<int>(j));
  // Each obstacle costs a test against every separating plane, each violator one against every plane: on a
  // cloud whose points are nearly all obstacles (a densely sampled sphere, where the tangent planes at the
  // star vertices leave millions of points inside) the enlargement would grow without bound. Beyond this
  // many obstacles it stops and keeps the best verified polytope so far (the paper result at least).
  const std::size_t obstacle_budget = std::max<std::size_t>(8 * obstacles.size(), 100000);
  for (int iteration = 0; iteration < options.large_iterations; ++iteration) {
    const Ellipsoid ellipsoid = inertia_ellipsoid(current, vertices_local_, faces);
    Planes planes;
    bool over_budget = false;
    for (int round = 0; round < 32; ++round) {
      planes = separating_planes(ellipsoid, local_, refs_, obstacles, options.margin);
      for (int face = 0; face < 6; ++face) planes.push_back(box_plane(options.box, query, face));
      // Finding one violator past the budget is enough to know the round is over it.
      const std::size_t room_left = obstacle_budget - std::min(obstacle_budget, obstacles.size());
      find_violators(planes, nullptr, local_, n_real_, options.verify_tolerance, violators_,
                     std::numeric_limits<double>::infinity(), room_left + 1);
      if (violators_.empty()) break;
      over_budget = obstacles.size() + violators_.size() > obstacle_budget;
      if (over_budget) break;
      obstacles.insert(obstacles.end(), violators_.begin(), violators_.end());
    }
    if (over_budget) break;  // planes has points inside: not a candidate
    current = reduce_verify_repair(planes, options, out);
    faces = faces_local_;
    const double volume = volume_and_faces(current, vertices_local_, faces);
    const bool progress = volume > 1.005 * best_volume;  // a round that gains under 0.5% ends the search
    if (volume > best_volume)
      best_volume = volume, best = current, best_vertices = vertices_local_, best_faces = faces_local_;
    if (!progress) break;
  }
  vertices_local_ = best_vertices;
  faces_local_ = best_faces;
  return best;
}

}  // namespace topomap::polytope
