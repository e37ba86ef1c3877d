// reproject: the rigid fast path (every keyframe of a polytope moved by one motion) gives the polytope a
// full rebuild from its point references gives, and polytopes whose keyframes moved apart are rebuilt.
#include <gtest/gtest.h>

#include <random>

#include "map_test_support.hpp"
#include "mapping/geometry/reproject.hpp"

namespace topomap::mapping {
namespace {

/// Geometry agreement bound between the moved and the rebuilt polytope, metres (both are exact up to
/// rounding; the maps' coordinates are tens of metres).
constexpr double kAgreement = 1e-9;

Eigen::Isometry3d random_motion(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-0.2, 0.2), shift(-2.0, 2.0);
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.rotate(Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(0.3, -0.2, 1.0).normalized()));
  M.translation() = Eigen::Vector3d(shift(rng), shift(rng), 0.1 * shift(rng));
  return M;
}

/// Each keyframe's new pose: its own random world-frame move (so no two keyframes move alike).
io::Poses moved_poses(const TopoMap& map, std::mt19937& rng) {
  io::Poses poses;
  for (const Keyframe& kf : map.keyframes) poses.push_back(random_motion(rng) * kf.T_world_keyframe);
  return poses;
}

/// The polytopes of `map` rebuilt from their references at the map's current poses.
TopoMap rebuilt(TopoMap map) {
  for (MapPolytope& p : map.polytopes) rebuild_polytope(map, p, PoseSet::optimised);
  return map;
}

void expect_same_geometry(const MapPolytope& moved, const MapPolytope& reference) {
  ASSERT_EQ(moved.A_world.rows(), reference.A_world.rows());
  EXPECT_LT((moved.A_world - reference.A_world).cwiseAbs().maxCoeff(), kAgreement);
  EXPECT_LT((moved.b_world - reference.b_world).cwiseAbs().maxCoeff(), kAgreement);
  EXPECT_NEAR(moved.volume_m3, reference.volume_m3, kAgreement * (1.0 + reference.volume_m3));
  ASSERT_EQ(moved.vertices_world.size(), reference.vertices_world.size());
  for (const Eigen::Vector3d& v : moved.vertices_world) {
    double nearest = 1e300;
    for (const Eigen::Vector3d& w : reference.vertices_world) nearest = std::min(nearest, (v - w).norm());
    EXPECT_LT(nearest, kAgreement) << "polytope " << moved.id;
  }
  EXPECT_LT((moved.aabb_min - reference.aabb_min).norm(), kAgreement);
  EXPECT_LT((moved.aabb_max - reference.aabb_max).norm(), kAgreement);
  EXPECT_TRUE(reference.contains(moved.interior_world, kAgreement));
}

TEST(Reproject, APolytopeOnOneKeyframeIsMovedRigidlyAndEqualsItsRebuild) {
  std::mt19937 rng(7);
  TopoMap map = testing::small_map();
  const ReprojectStats stats = reproject(map, moved_poses(map, rng));
  EXPECT_EQ(stats.polytopes, map.polytopes.size());
  EXPECT_EQ(stats.polytopes_moved_rigidly, map.polytopes.size());
  EXPECT_EQ(stats.polytopes_rebuilt, 0u);
  const TopoMap reference = rebuilt(map);
  for (std::size_t k = 0; k < map.polytopes.size(); ++k)
    expect_same_geometry(map.polytopes[k], reference.polytopes[k]);
}

TEST(Reproject, APolytopeWhoseKeyframesMovedApartIsRebuiltAndChecked) {
  std::mt19937 rng(11);
  TopoMap map = testing::small_map();
  map.polytopes[1].source_keyframes.push_back(map.polytopes[0].anchor);
  const ReprojectStats stats = reproject(map, moved_poses(map, rng));
  EXPECT_EQ(stats.polytopes_rebuilt, 1u);
  EXPECT_EQ(stats.polytopes_moved_rigidly, map.polytopes.size() - 1);
  const TopoMap reference = rebuilt(map);
  for (std::size_t k = 0; k < map.polytopes.size(); ++k)
    expect_same_geometry(map.polytopes[k], reference.polytopes[k]);
}

TEST(Reproject, KeyframesMovedTogetherKeepTheirSharedPolytopeRigid) {
  std::mt19937 rng(3);
  TopoMap map = testing::small_map();
  map.polytopes[1].source_keyframes.push_back(map.polytopes[0].anchor);
  const Eigen::Isometry3d M = random_motion(rng);
  io::Poses poses;
  for (const Keyframe& kf : map.keyframes) poses.push_back(M * kf.T_world_keyframe);
  const ReprojectStats stats = reproject(map, poses);
  EXPECT_EQ(stats.polytopes_moved_rigidly, map.polytopes.size());
  EXPECT_EQ(stats.points_inside, 0u);
  const TopoMap reference = rebuilt(map);
  for (std::size_t k = 0; k < map.polytopes.size(); ++k)
    expect_same_geometry(map.polytopes[k], reference.polytopes[k]);
}

TEST(Reproject, TheDisplacementBoundsHowFarEachPolytopeMovedAndIsZeroWhenItDidNot) {
  std::mt19937 rng(5);
  TopoMap map = testing::small_map();
  io::Poses poses;
  for (const Keyframe& kf : map.keyframes) poses.push_back(kf.T_world_keyframe);
  const KeyframeId moved = map.polytopes[0].anchor;
  poses[moved] = random_motion(rng) * poses[moved];
  const TopoMap before = map;
  const ReprojectStats stats = reproject(map, poses);
  ASSERT_EQ(stats.displacement_m.size(), map.polytopes.size());
  for (std::size_t k = 0; k < map.polytopes.size(); ++k) {
    if (map.polytopes[k].anchor != moved) {
      EXPECT_EQ(stats.displacement_m[k], 0.0) << "polytope " << k;
      continue;
    }
    // No vertex moved farther than the bound, and the bound is not loose by more than sqrt(2) times the
    // box's reach: some vertex moved at least a third of it.
    double farthest = 0.0;
    for (std::size_t v = 0; v < map.polytopes[k].vertices_world.size(); ++v)
      farthest = std::max(
          farthest, (map.polytopes[k].vertices_world[v] - before.polytopes[k].vertices_world[v]).norm());
    EXPECT_GT(farthest, 0.0);
    EXPECT_LE(farthest, stats.displacement_m[k] + 1e-12);
    EXPECT_GT(farthest, stats.displacement_m[k] / 3.0);
  }
}

TEST(Reproject, APolytopeWhosePlanesBoundNothingAfterTheMoveKeepsItsGeometryAndIsListedForRegeneration) {
  TopoMap map = testing::small_map();
  MapPolytope& p = map.polytopes[1];
  const KeyframeId other = map.polytopes[0].anchor;
  ASSERT_NE(other, p.anchor);
  // A floor plane through a point of another keyframe, 5 m below polytope 1's query: it bounds nothing
  // once that keyframe moves 100 m up (the floor then lies above the box's top).
  Keyframe& kf = map.keyframes[other];
  const Eigen::Vector3d floor_world =
      map.keyframes[p.anchor].T_world_keyframe * (p.query_local - Eigen::Vector3d(0, 0, 5));
  kf.points_local.push_back(kf.T_world_keyframe.inverse() * floor_world);
  PlaneRef floor;
  floor.kind = PlaneRef::Kind::axis;
  floor.box_face = 4;
  floor.offset_ref = PointRef{other, static_cast<std::uint32_t>(kf.points_local.size() - 1)};
  p.planes.push_back(floor);
  p.source_keyframes.push_back(other);
  rebuild_polytope(map, p, PoseSet::optimised);
  const MapPolytope before = p;
  io::Poses poses;
  for (const Keyframe& k : map.keyframes) poses.push_back(k.T_world_keyframe);
  poses[other].translation().z() += 100.0;
  ReprojectStats stats;
  ASSERT_NO_THROW(stats = reproject(map, poses));
  EXPECT_EQ(stats.polytopes_unbuilt, 1u);
  ASSERT_EQ(stats.unbuilt_reasons.size(), 1u);
  EXPECT_NE(stats.unbuilt_reasons[0].find("polytope 1"), std::string::npos) << stats.unbuilt_reasons[0];
  ASSERT_EQ(stats.violated.size(), 1u);
  EXPECT_EQ(stats.violated[0], p.id);
  EXPECT_EQ(stats.polytopes_violated, 1u);
  // Its anchor did not move: its geometry is as before, consistent, not half rebuilt.
  EXPECT_EQ(p.A_world, before.A_world);
  EXPECT_EQ(p.b_world, before.b_world);
  testing::expect_same_vectors(p.vertices_world, before.vertices_world);
  EXPECT_EQ(p.volume_m3, before.volume_m3);
}

TEST(Reproject, AWrongNumberOfPosesIsRefused) {
  TopoMap map = testing::small_map();
  io::Poses poses(map.keyframes.size() + 1, Eigen::Isometry3d::Identity());
  EXPECT_THROW(reproject(map, poses), std::invalid_argument);
}

}  // namespace
}  // namespace topomap::mapping
