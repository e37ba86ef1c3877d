#include "mapping/geometry/reproject.hpp"

#include <algorithm>
#include <stdexcept>

#include "mapping/geometry/map_geometry.hpp"

namespace topomap::mapping {

namespace {
constexpr double kInsideTolerance = 1e-9;  // metres, as polytope/'s point-free guarantee
/// Two keyframe moves count as one rigid move of a polytope when they place every point of the
/// polytope's bounding box within this distance of each other, metres (far below the point-free
/// tolerance's scale of concern: the rebuilt planes agree with the moved ones to about 1e-12 m).
constexpr double kRigidTolerance = 1e-10;

std::size_t count_points_inside(const TopoMap& map, const MapPolytope& polytope) {
  std::size_t inside = 0;
  for (KeyframeId id : polytope.source_keyframes) {
    const Keyframe& kf = map.keyframes.at(id);
    for (const auto& p_local : kf.points_local) {
      const Eigen::Vector3d p = kf.T_world_keyframe * p_local;
      if (((polytope.A_world * p - polytope.b_world).array() < -kInsideTolerance).all()) ++inside;
    }
  }
  return inside;
}

/// Bound on |D1 x - D2 x| over the polytope's bounding box: |R1 - R2|_F |x|max + |t1 - t2|.
double move_difference(const Eigen::Isometry3d& D1, const Eigen::Isometry3d& D2, const MapPolytope& p) {
  const double reach = p.aabb_min.cwiseAbs().cwiseMax(p.aabb_max.cwiseAbs()).norm();
  return (D1.linear() - D2.linear()).norm() * reach + (D1.translation() - D2.translation()).norm();
}

/// The world-frame move shared by every keyframe the polytope draws on, if there is one.
bool common_move(const MapPolytope& p, const std::vector<Eigen::Isometry3d>& move, Eigen::Isometry3d& D) {
  D = move.at(p.anchor);
  for (const KeyframeId id : p.source_keyframes) {
    if (move_difference(move.at(id), D, p) > kRigidTolerance) return false;
  }
  return true;
}

/// Moves the derived geometry by the world-frame motion D (x' = D x): a.x <= b becomes
/// (R a).x' <= b + (R a).t; vertices and interior point move, depth and volume do not change.
void move_rigidly(MapPolytope& p, const Eigen::Isometry3d& D) {
  const Eigen::Matrix3d& R = D.linear();
  p.A_world = p.A_world * R.transpose();
  p.b_world += p.A_world * D.translation();
  for (Eigen::Vector3d& v : p.vertices_world) v = D * v;
  p.interior_world = D * p.interior_world;
  p.aabb_min = p.aabb_max = p.vertices_world.front();
  for (const Eigen::Vector3d& v : p.vertices_world) {
    p.aabb_min = p.aabb_min.cwiseMin(v);
    p.aabb_max = p.aabb_max.cwiseMax(v);
  }
}
}  // namespace

ReprojectStats reproject(TopoMap& map, const io::Poses& T_world_keyframe) {
  if (T_world_keyframe.size() != map.keyframes.size()) {
    throw std::invalid_argument("reproject: " + std::to_string(T_world_keyframe.size()) + " poses for " +
                                std::to_string(map.keyframes.size()) + " keyframes");
  }
  // Each keyframe's world-frame move, new pose times old pose inverse.
  std::vector<Eigen::Isometry3d> move(map.keyframes.size());
  for (std::size_t k = 0; k < map.keyframes.size(); ++k) {
    move[k] = T_world_keyframe[k] * map.keyframes[k].T_world_keyframe.inverse();
    map.keyframes[k].T_world_keyframe = T_world_keyframe[k];
  }
  ReprojectStats stats;
  stats.displacement_m.reserve(map.polytopes.size());
  for (auto& polytope : map.polytopes) {
    ++stats.polytopes;
    double displacement = move_difference(move.at(polytope.anchor), Eigen::Isometry3d::Identity(), polytope);
    for (const KeyframeId id : polytope.source_keyframes)
      displacement =
          std::max(displacement, move_difference(move.at(id), Eigen::Isometry3d::Identity(), polytope));
    stats.displacement_m.push_back(displacement);
    Eigen::Isometry3d D;
    if (!polytope.vertices_world.empty() && common_move(polytope, move, D)) {
      // Every point it draws on moved by D: the rebuilt polytope is this one moved by D, and stays free.
      move_rigidly(polytope, D);
      ++stats.polytopes_moved_rigidly;
      continue;
    }
    try {
      rebuild_polytope(map, polytope, PoseSet::optimised);
    } catch (const std::runtime_error& e) {
      // Its keyframes moved so far apart that the planes rebuilt from their points bound no region (a
      // facet's three points on keyframes that moved apart can turn its normal): it keeps its last
      // geometry (rebuild_polytope leaves it), moved with its anchor, and is listed for regeneration like
      // one with points inside.
      move_rigidly(polytope, move.at(polytope.anchor));
      ++stats.polytopes_unbuilt;
      stats.unbuilt_reasons.push_back(e.what());
      ++stats.polytopes_violated;
      stats.violated.push_back(polytope.id);
      continue;
    }
    ++stats.polytopes_rebuilt;
    if (polytope.source_keyframes.size() > 1) {
      const std::size_t inside = count_points_inside(map, polytope);
      stats.points_inside += inside;
      if (inside > 0) {
        ++stats.polytopes_violated;
        stats.violated.push_back(polytope.id);
      }
    }
  }
  return stats;
}

}  // namespace topomap::mapping
