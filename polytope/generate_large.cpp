// Large mode (docs/algorithm.md, "Large mode"): FIRI-like enlargement of the paper-mode polytope.
#include <algorithm>
#include <limits>

#include "polytope/box.hpp"
#include "polytope/enlarge.hpp"
#include "polytope/pipeline.hpp"
#include "polytope/verify_repair.hpp"

namespace topomap::polytope {

Planes PolytopeGenerator::enlarge(const Eigen::Vector3d& query, const Options& options, Polytope& out,
                                  const ReducedPolytope* relaxed) {
  ReducedPolytope best = reduced_;  // the paper result
  Planes box;
  for (int face = 0; face < 6; ++face) box.push_back(box_plane(options.box, query, face));
  // Obstacles: the star vertices that are input points (the point-free star polytope's boundary); points
  // found inside a candidate join them, so the final polytope is checked against every point. A point on a
  // box face is kept out by that face and gets no plane of its own (as the bounds in IRIS and FIRI): the
  // room's floor and ceiling points lie on its box, and the tangent planes through the floor samples
  // nearest to the ellipsoid tilted through the floor (room, 5 rounds: 374.5 -> 382.5 m^3).
  std::vector<int> obstacles;
  for (std::size_t j = 0; j < n_real_; ++j) {
    if (star_index_[j] < 0) continue;
    bool on_box = false;
    for (const Plane& face : box) on_box = on_box || face.signed_distance(local_[j]) >= 0.0;
    if (!on_box) obstacles.push_back(static_cast<int>(j));
  }
  // Each obstacle costs a test against every separating plane, each violator one against every plane: on a
  // cloud whose points are nearly all obstacles (a densely sampled sphere, where the tangent planes at the
  // star vertices leave millions of points inside) the enlargement would grow without bound. Beyond this
  // many obstacles it stops and keeps the best verified polytope so far (the paper result at least).
  const std::size_t obstacle_budget = std::max<std::size_t>(8 * obstacles.size(), 100000);
  bool best_checked = true;  // the paper result is verified
  for (int iteration = 0; iteration < options.large_iterations; ++iteration) {
    // Around the last candidate (reduced_; the paper result first).
    const Ellipsoid ellipsoid = inertia_ellipsoid(reduced_.kept, reduced_.vertices, reduced_.faces);
    Planes planes = separating_planes(ellipsoid, local_, refs_, obstacles, options.margin);
    planes.insert(planes.end(), box.begin(), box.end());
    // The reduced planes are verified. Finding one violator past the budget is enough to know the round is
    // over it.
    const std::size_t room_left = obstacle_budget - std::min(obstacle_budget, obstacles.size());
    reduce_and_verify(planes, options, out, room_left + 1);
    const bool checked = violators_.empty();
    if (!checked) {
      if (obstacles.size() + violators_.size() > obstacle_budget) break;  // not a candidate
      // Planes through the points found inside, after the kept ones: the polytope only shrinks, so no other
      // point comes inside and a second pass over every point is not needed for the next round; the result
      // is verified at the end.
      obstacles.insert(obstacles.end(), violators_.begin(), violators_.end());
      planes = separating_planes(ellipsoid, local_, refs_, violators_, options.margin, reduced_.kept);
      reduce(planes, out);
    }
    // A round that gains under 0.5 % ends the search.
    const bool progress = reduced_.volume_m3 > 1.005 * best.volume_m3;
    if (reduced_.volume_m3 > best.volume_m3) best = reduced_, best_checked = checked;
    if (!progress) break;
  }
  // The relaxed paper polytope, when larger, is the result: the rounds start from the paper polytope as
  // convexified, not relaxed (from the relaxed one they gave the cross 486.5 instead of 488.5 m^3).
  if (relaxed != nullptr && relaxed->volume_m3 > best.volume_m3) {
    reduced_ = *relaxed;
    return relaxed->kept;
  }
  reduced_ = best;
  // Every point against the result; anything inside (none, by construction) is cut off by the repair.
  return best_checked ? best.kept : reduce_verify_repair(best.kept, options, out);
}

}  // namespace topomap::polytope
