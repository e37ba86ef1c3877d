// The pipeline on a synthetic corridor: keyframes when the sensor leaves its polytope, overlapping
// polytopes free of every wall point, and a deformation that moves polytopes with their keyframes.
#include "mapping/pipeline/keyframe_manager.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "tests/support/temp_dir.hpp"

#include "mapping/geometry/connectivity.hpp"
#include "mapping/geometry/reproject.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/pipeline/evaluation.hpp"
#include "mapping/pipeline/polytope_factory.hpp"

namespace topomap::mapping {
namespace {

/// Walls of a corridor 8 m wide along x (y = +-4), closed at x = -10 and x = 110, sampled every 0.2 m;
/// with `pillars`, round pillars (0.3 m radius) stand along it off the centre line.
std::vector<Eigen::Vector3d> corridor_world(bool pillars = false) {
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; pillars && k < 12; ++k) {
    const Eigen::Vector2d c(3.0 + 9.0 * k, (k % 2 ? 2.2 : -2.5));
    for (double z = -1.7; z <= 2.5; z += 0.2)
      for (int a = 0; a < 24; ++a)
        points.emplace_back(c.x() + 0.3 * std::cos(a * M_PI / 12), c.y() + 0.3 * std::sin(a * M_PI / 12), z);
  }
  for (double z = -1.7; z <= 2.5; z += 0.2) {
    for (double x = -10.0; x <= 110.0; x += 0.2) {
      points.emplace_back(x, -4.0, z);
      points.emplace_back(x, 4.0, z);
    }
    for (double y = -4.0; y <= 4.0; y += 0.2) {
      points.emplace_back(-10.0, y, z);
      points.emplace_back(110.0, y, z);
    }
  }
  return points;
}

struct CorridorRun {
  std::vector<Eigen::Vector3d> world;
  MappingConfig config;
  std::unique_ptr<KeyframeManager> manager;

  explicit CorridorRun(int neighbour_keyframes = 0, const std::string& mode = "paper", bool pillars = false,
                       bool relax = true)
      : world(corridor_world(pillars)) {
    config.loop_closure = false;
    config.neighbour_keyframes = neighbour_keyframes;
    config.polytope_mode = polytope::mode_from_string(mode);
    config.polytope_relax = relax;
    manager = std::make_unique<KeyframeManager>(config);
    for (int i = 0; i <= 100; ++i) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = Eigen::Vector3d(i, 0.3 * std::sin(0.1 * i), 0.0);
      std::vector<Eigen::Vector3d> scan;
      for (const auto& p : world)
        if ((p - T.translation()).norm() < 40.0) scan.push_back(T.inverse() * p);
      manager->add_frame(static_cast<std::size_t>(i), 0.1 * i, scan, T);
    }
    manager->finish();
  }
};

TEST(KeyframeManager, CorridorKeyframesPolytopesAndConnectivity) {
  CorridorRun run;
  const TopoMap& map = run.manager->map();
  EXPECT_GE(map.keyframes.size(), 6u);   // 100 m with polytopes at most 20 m long
  EXPECT_LE(map.keyframes.size(), 40u);  // but not one per frame
  EXPECT_EQ(map.polytopes.size(), map.keyframes.size());
  EXPECT_EQ(run.manager->stats().polytope_failures, 0u);
  // Consecutive polytopes overlap: at least a chain of edges.
  EXPECT_GE(map.edges.size(), map.polytopes.size() - 1);
  for (std::size_t i = 1; i < map.polytopes.size(); ++i) {
    bool linked = false;
    for (const auto& e : map.edges) linked |= (e.i == i - 1 && e.j == i) || (e.i == i && e.j == i - 1);
    EXPECT_TRUE(linked) << "polytopes " << i - 1 << " and " << i << " do not overlap";
  }
  for (const auto& polytope : map.polytopes) {
    EXPECT_GT(polytope.volume_m3, 50.0);
    for (const auto& p : run.world) ASSERT_FALSE(polytope.contains(p, -1e-6)) << "wall point inside";
  }
  // Every frame's sensor position is in some polytope.
  for (int i = 0; i <= 100; ++i) {
    const Eigen::Vector3d s(i, 0.3 * std::sin(0.1 * i), 0.0);
    bool inside = false;
    for (const auto& polytope : map.polytopes) inside |= polytope.contains(s);
    EXPECT_TRUE(inside) << "frame " << i;
  }
}

// polytope_relax reaches the generator: without the relaxation the polytopes are the paper's, smaller.
TEST(KeyframeManager, PolytopeRelaxKeyChoosesTheRelaxation) {
  const CorridorRun relaxed(0, "paper", true);
  const CorridorRun pushed(0, "paper", true, false);
  double relaxed_m3 = 0.0, pushed_m3 = 0.0;
  for (const auto& p : relaxed.manager->map().polytopes) relaxed_m3 += p.volume_m3;
  for (const auto& p : pushed.manager->map().polytopes) {
    pushed_m3 += p.volume_m3;
    for (const auto& x : pushed.world) ASSERT_FALSE(p.contains(x, -1e-6)) << "wall point inside";
  }
  std::printf("corridor with pillars: %.1f m^3 relaxed, %.1f m^3 not\n", relaxed_m3, pushed_m3);
  EXPECT_GT(relaxed_m3, pushed_m3 * 1.01);
}

TEST(KeyframeManager, DeformationMovesPolytopesWithTheirKeyframes) {
  CorridorRun run;
  TopoMap map = run.manager->map();
  const TopoMap before = map;
  io::Poses poses;
  std::vector<Eigen::Isometry3d> motion;
  for (const auto& kf : map.keyframes) {
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();  // a bend growing along the corridor
    M.rotate(Eigen::AngleAxisd(0.002 * kf.T_world_keyframe.translation().x(), Eigen::Vector3d::UnitZ()));
    M.translation() = Eigen::Vector3d(0.0, 0.01 * kf.T_world_keyframe.translation().x(), 0.0);
    motion.push_back(M);
    poses.push_back(M * kf.T_world_keyframe);
  }
  const ReprojectStats stats = reproject(map, poses);
  EXPECT_EQ(stats.polytopes, map.polytopes.size());
  EXPECT_EQ(stats.points_inside, 0u);
  for (std::size_t k = 0; k < map.polytopes.size(); ++k) {
    const MapPolytope& a = before.polytopes[k];
    const MapPolytope& b = map.polytopes[k];
    EXPECT_NEAR(a.volume_m3, b.volume_m3, 1e-6 * a.volume_m3);
    const Eigen::Isometry3d& M = motion[a.anchor];
    EXPECT_TRUE(b.contains(M * a.interior_world, 1e-9));
    for (const auto& v : a.vertices_world) EXPECT_TRUE(b.contains(M * v, 1e-6));
    // Free of the wall points as its keyframe saw them, moved with it.
    const Keyframe& kf = map.keyframes[a.anchor];
    for (const auto& p : kf.points_local) ASSERT_FALSE(b.contains(kf.T_world_keyframe * p, -1e-6));
  }
}

TEST(KeyframeManager, LargeModePlanesFollowTheirKeyframeAndSurviveTheMapFile) {
  CorridorRun large(0, "large", true);
  const TopoMap& map = large.manager->map();
  std::size_t fixed_planes = 0;
  for (std::size_t k = 0; k < map.polytopes.size(); ++k) {
    for (const auto& plane : map.polytopes[k].planes)
      fixed_planes += plane.kind == PlaneRef::Kind::fixed ? 1 : 0;
    for (const auto& p : large.world) ASSERT_FALSE(map.polytopes[k].contains(p, -1e-6));
  }
  EXPECT_GT(fixed_planes, 0u) << "large mode should add planes of stored normals";
  // A rotated keyframe rotates its stored normals too.
  TopoMap moved = map;
  io::Poses poses;
  for (const auto& kf : moved.keyframes) {
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
    M.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    poses.push_back(M * kf.T_world_keyframe);
  }
  reproject(moved, poses);
  update_connectivity(moved, large.config.connectivity_min_depth);
  for (std::size_t k = 0; k < moved.polytopes.size(); ++k) {
    EXPECT_NEAR(moved.polytopes[k].volume_m3, map.polytopes[k].volume_m3, 1e-6 * map.polytopes[k].volume_m3);
    const Keyframe& kf = moved.keyframes[moved.polytopes[k].anchor];
    for (const auto& p : kf.points_local)
      ASSERT_FALSE(moved.polytopes[k].contains(kf.T_world_keyframe * p, -1e-6));
  }
  testing::TempDir dir;
  save_map(dir.file("m.topomap"), moved);
  const TopoMap back = load_map(dir.file("m.topomap"));
  ASSERT_EQ(back.polytopes.size(), moved.polytopes.size());
  for (std::size_t k = 0; k < back.polytopes.size(); ++k) {
    ASSERT_EQ(back.polytopes[k].planes.size(), moved.polytopes[k].planes.size());
    for (std::size_t i = 0; i < back.polytopes[k].planes.size(); ++i) {
      EXPECT_EQ(back.polytopes[k].planes[i].kind, moved.polytopes[k].planes[i].kind);
      EXPECT_EQ(back.polytopes[k].planes[i].fixed_normal_local,
                moved.polytopes[k].planes[i].fixed_normal_local);
    }
  }
}

TEST(KeyframeManager, NonRigidDeformationIsFoundAndRepaired) {
  CorridorRun run(2);  // polytopes draw on their keyframe and the two before it
  TopoMap map = run.manager->map();
  io::Poses poses;
  for (const auto& kf : map.keyframes) {
    Eigen::Isometry3d T = kf.T_world_keyframe;  // every other keyframe 0.6 m sideways: walls disagree
    if (kf.id % 2) T.translation().y() += 0.6;
    poses.push_back(T);
  }
  const ReprojectStats stats = reproject(map, poses);
  ASSERT_GT(stats.polytopes_violated, 0u);
  for (PolytopeId id : stats.violated) {
    PolytopeFailure failure;
    ASSERT_TRUE(regenerate_polytope(map, id, run.config, failure)) << failure.reason;
  }
  for (const auto& polytope : map.polytopes) {
    EXPECT_GT(polytope.volume_m3, 10.0);
    for (KeyframeId k : polytope.source_keyframes) {
      const Keyframe& kf = map.keyframes[k];
      for (const auto& p : kf.points_local)
        ASSERT_FALSE(polytope.contains(kf.T_world_keyframe * p, -1e-9)) << "polytope " << polytope.id;
    }
  }
}

/// The scan of the corridor from `T` (lidar frame), as CorridorRun makes it.
std::vector<Eigen::Vector3d> corridor_scan(const std::vector<Eigen::Vector3d>& world,
                                           const Eigen::Isometry3d& T) {
  std::vector<Eigen::Vector3d> scan;
  for (const auto& p : world)
    if ((p - T.translation()).norm() < 40.0) scan.push_back(T.inverse() * p);
  return scan;
}

TEST(KeyframeManager, ScansThatObservedTooLittleMakeNoKeyframe) {
  const std::vector<Eigen::Vector3d> world = corridor_world();
  MappingConfig config;
  config.loop_closure = false;
  KeyframeManager manager(config);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector3d> one_wall;  // only the wall at y = +4: half the azimuth sectors at most
  for (const auto& p : corridor_scan(world, Eigen::Isometry3d::Identity()))
    if (p.y() > 0.0 && std::abs(p.x()) < 10.0) one_wall.push_back(p);
  ASSERT_GE(one_wall.size(), 1000u);
  const std::vector<std::vector<Eigen::Vector3d>> nothing = {
      {},                                                           // an empty scan
      std::vector<Eigen::Vector3d>(5000, Eigen::Vector3d::Zero()),  // a file of zeros
      std::vector<Eigen::Vector3d>(5000, Eigen::Vector3d(nan, 0, 0)),
      one_wall,
  };
  for (std::size_t i = 0; i < nothing.size(); ++i) {
    EXPECT_NE(why_unobserved(nothing[i], config), "") << "scan " << i;
    manager.add_frame(i, 0.1 * static_cast<double>(i), nothing[i], Eigen::Isometry3d::Identity());
  }
  EXPECT_TRUE(manager.map().keyframes.empty());
  EXPECT_TRUE(manager.map().polytopes.empty());
  EXPECT_EQ(manager.stats().keyframes_unobserved, nothing.size());
  EXPECT_EQ(manager.stats().polytope_failures, 0u);
  // The first frame that observed its surroundings makes the first keyframe.
  const std::vector<Eigen::Vector3d> scan = corridor_scan(world, Eigen::Isometry3d::Identity());
  EXPECT_EQ(why_unobserved(scan, config), "");
  manager.add_frame(nothing.size(), 1.0, scan, Eigen::Isometry3d::Identity());
  ASSERT_EQ(manager.map().keyframes.size(), 1u);
  EXPECT_EQ(manager.map().keyframes[0].frame_index, nothing.size());
  // The rule is the configuration's: a lower minimum accepts the one-wall scan.
  MappingConfig narrow = config;
  narrow.keyframe_min_azimuth_coverage = 0.1;
  EXPECT_EQ(why_unobserved(one_wall, narrow), "");
}

TEST(KeyframeManager, TheGroundTruthEvaluationStopsWhenAsked) {
  CorridorRun run;
  const TopoMap& map = run.manager->map();
  io::Poses truth;
  for (int i = 0; i <= 100; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(i, 0.3 * std::sin(0.1 * i), 0.0);
    truth.push_back(T);
  }
  std::vector<Eigen::Vector3d> surface = run.world;
  surface.emplace_back(0.0, 0.0, 0.0);  // the sensor's first position: deep inside the first polytope
  const auto all = points_inside(map, truth, surface, 0.1);
  ASSERT_TRUE(all.has_value());
  EXPECT_EQ(*all, 1u);
  std::size_t asked = 0;
  EXPECT_EQ(points_inside(map, truth, surface, 0.1, [&] { return ++asked, false; }), all);
  EXPECT_GE(asked, map.polytopes.size());
  // Asked to stop after the third question: abandoned, no partial count.
  std::size_t questions = 0;
  EXPECT_FALSE(points_inside(map, truth, surface, 0.1, [&] { return ++questions > 3; }).has_value());
  EXPECT_EQ(questions, 4u);
}

}  // namespace
}  // namespace topomap::mapping
