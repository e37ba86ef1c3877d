// The procedural world: the road stays clear, objects stand apart and on the ground, the ground lies the
// sensor height below the sensor, and a seed always gives the same world.
#include <gtest/gtest.h>

#include <filesystem>

#include "tools/simulate/footprint.hpp"
#include "tools/simulate/ground.hpp"
#include "tools/simulate/path_samples.hpp"
#include "tools/simulate/trajectory.hpp"
#include "tools/simulate/world_layout.hpp"

namespace topomap::simulate {
namespace {

Footprint footprint_of(const BoxObject& b) {
  return {b.center_xy, 0.5 * b.size.head<2>(), b.yaw};
}

double nearest_path_distance(const Eigen::Vector2d& xy, const io::Poses& poses) {
  double best = 1e9;
  for (const auto& T : poses) best = std::min(best, (T.translation().head<2>() - xy).norm());
  return best;
}

class LoopWorld : public ::testing::Test {
 protected:
  void SetUp() override { world = layout_world(poses, options, 42); }
  io::Poses poses = builtin_loop_trajectory(800);
  WorldOptions options;
  World world;
};

TEST_F(LoopWorld, HasEveryKindOfObject) {
  std::size_t buildings = 0, cars = 0;
  for (const BoxObject& b : world.boxes) (b.label == SurfaceLabel::building ? buildings : cars) += 1;
  EXPECT_GT(buildings, 10u);
  EXPECT_GT(cars, 5u);
  EXPECT_GT(world.poles.size(), 10u);
  EXPECT_GT(world.trees.size(), 20u);
}

TEST_F(LoopWorld, BuildingsKeepClearOfTheRoadAndOfEachOther) {
  for (std::size_t i = 0; i < world.boxes.size(); ++i) {
    const Footprint f = footprint_of(world.boxes[i]);
    const double clearance = world.boxes[i].label == SurfaceLabel::building ? options.building_clearance
                                                                            : options.verge_clearance - 0.9;
    for (const auto& T : poses)
      ASSERT_GE(f.distance_to(T.translation().head<2>()), clearance - 0.5) << "box " << i;
    for (std::size_t j = i + 1; j < world.boxes.size(); ++j) {
      EXPECT_FALSE(f.overlaps(footprint_of(world.boxes[j]), 0.0)) << "boxes " << i << " and " << j;
    }
  }
  // The layout checks clearance against path samples 1 m apart, so poses may be up to 0.5 m nearer.
  for (const PoleObject& p : world.poles) {
    EXPECT_GE(nearest_path_distance(p.center_xy, poses), options.verge_clearance - 0.5);
  }
  for (const TreeObject& t : world.trees) {
    EXPECT_GE(nearest_path_distance(t.center_xy, poses) - t.crown_radius, options.verge_clearance - 0.5);
  }
}

TEST_F(LoopWorld, ObjectsReachBelowTheGroundSoNoGapShows) {
  for (const BoxObject& b : world.boxes) {
    for (const Eigen::Vector2d& c : footprint_of(b).corners()) {
      const auto ground = world.grounds.front().height_at(c.x(), c.y());
      ASSERT_TRUE(ground.has_value());
      EXPECT_LT(b.base_z, *ground);
    }
  }
  for (const PoleObject& p : world.poles)
    EXPECT_LT(p.base_z, *world.grounds.front().height_at(p.center_xy.x(), p.center_xy.y()));
}

TEST_F(LoopWorld, GroundIsTheSensorHeightBelowEverySensorPose) {
  // A flat loop driven again at the same height is one pass: one ground for every frame.
  ASSERT_EQ(world.grounds.size(), 1u);
  ASSERT_EQ(world.ground_of_pose, std::vector<std::uint32_t>(poses.size(), 0));
  for (const auto& T : poses) {
    const auto ground = world.grounds.front().height_at(T.translation().x(), T.translation().y());
    ASSERT_TRUE(ground.has_value());
    EXPECT_NEAR(T.translation().z() - *ground, options.sensor_height, 1e-6);
  }
}

TEST_F(LoopWorld, GroundCoversTheLidarRangeAroundThePath) {
  const Eigen::Vector3d p = poses[100].translation();
  EXPECT_TRUE(world.grounds.front().height_at(p.x() + 0.9 * options.ground_radius, p.y()).has_value() ||
              world.grounds.front().height_at(p.x() - 0.9 * options.ground_radius, p.y()).has_value());
  EXPECT_FALSE(world.grounds.front().height_at(p.x() + 3 * options.ground_radius + 200, p.y()).has_value());
}

TEST_F(LoopWorld, SameSeedSameWorldOtherSeedOtherWorld) {
  const World again = layout_world(poses, options, 42);
  ASSERT_EQ(again.boxes.size(), world.boxes.size());
  for (std::size_t i = 0; i < world.boxes.size(); ++i) {
    EXPECT_EQ(again.boxes[i].center_xy, world.boxes[i].center_xy);
    EXPECT_EQ(again.boxes[i].size, world.boxes[i].size);
  }
  const World other = layout_world(poses, options, 43);
  ASSERT_FALSE(other.boxes.empty());
  EXPECT_NE(other.boxes.front().center_xy, world.boxes.front().center_xy);
}

TEST(KittiWorld, SensorIsTheKittiHeightAboveTheGroundExceptWhereTheTruthDisagreesWithItself) {
  const std::string path = std::string(TOPOMAP_SHARED_DIR) + "/data/kitti/poses/00.txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (../shared absent)";
  const io::Poses poses = kitti_trajectory(path, kitti00_calibration().T_cam0_velo, 0, 1700);
  const WorldOptions options;
  const World world = layout_world(poses, options, 1);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    // KITTI's ground truth is 0.7-0.9 m higher on frames 113-203 than on their revisit 1563-1636, so one
    // ground cannot lie 1.73 m below both passes: test the poses with no other pass within 10 m.
    bool other_pass_near = false;
    for (std::size_t j = 0; j < poses.size() && !other_pass_near; ++j) {
      const std::size_t gap = i > j ? i - j : j - i;
      other_pass_near =
          gap > 100 && (poses[j].translation() - poses[i].translation()).head<2>().norm() < 10.0;
    }
    if (other_pass_near) continue;
    const Eigen::Vector3d p = poses[i].translation();
    const auto ground = world.grounds[world.ground_of_pose[i]].height_at(p.x(), p.y());
    ASSERT_TRUE(ground.has_value()) << "frame " << i;
    EXPECT_NEAR(p.z() - *ground, options.sensor_height, 0.1) << "frame " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1400u);
}

TEST(GroundHeightfield, InterpolatesOnTheTwoTrianglesOfEachCell) {
  GroundHeightfield g(Eigen::Vector2d(10.0, 20.0), 2.0, 1, 1);
  g.set_cell_present(0, 0, true);
  g.set_vertex_height(0, 0, 0.0);
  g.set_vertex_height(1, 0, 1.0);
  g.set_vertex_height(1, 1, 3.0);
  g.set_vertex_height(0, 1, 10.0);
  EXPECT_NEAR(*g.height_at(12.0, 20.0), 1.0, 1e-12);
  EXPECT_NEAR(*g.height_at(12.0, 22.0), 3.0, 1e-12);
  EXPECT_NEAR(*g.height_at(11.0, 21.0), 1.5, 1e-12);  // on the diagonal: mean of its two ends
  EXPECT_NEAR(*g.height_at(11.5, 20.5), 0.75 * 1.0 + 0.25 * (3.0 - 1.0), 1e-12);    // lower triangle
  EXPECT_NEAR(*g.height_at(10.5, 21.5), 0.75 * 10.0 + 0.25 * (3.0 - 10.0), 1e-12);  // upper triangle
  EXPECT_FALSE(g.height_at(9.0, 21.0).has_value());
}

}  // namespace
}  // namespace topomap::simulate
