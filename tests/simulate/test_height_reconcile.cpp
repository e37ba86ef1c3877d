// The height reconciliation of the simulator's truth: a trajectory that comes back to a place at another
// height gets one consistent height there, moved smoothly along the path; x-y and orientations stay; a
// trajectory without conflicts is returned as it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "tests/simulate/yaw_pose.hpp"
#include "tools/simulate/height_reconcile.hpp"
#include "tools/simulate/simulator.hpp"
#include "tools/simulate/trajectory.hpp"
#include "tools/simulate/world_layout.hpp"

namespace topomap::simulate {
namespace {

/// Out along +x for 200 m at z = 0, a U-turn, back 6 m beside it and `drop` metres lower from 50 m after
/// the turn (ground truth drifting in height), 1 m a frame.
io::Poses out_and_back(double drop) {
  io::Poses poses;
  constexpr double kPi = 3.14159265358979323846;
  for (int i = 0; i <= 200; ++i) poses.push_back(yaw_pose(i, 0.0, 0.0, 0.0));
  for (int k = 1; k < 10; ++k)
    poses.push_back(yaw_pose(200.0 + 3.0 * std::sin(kPi * k / 10), 3.0 * (1.0 - std::cos(kPi * k / 10)),
                             -drop * 0.1 * k / 10, kPi * k / 10));
  for (int i = 200; i >= 0; --i)
    poses.push_back(yaw_pose(i, 6.0, -drop * (0.1 + 0.9 * std::min(1.0, (200 - i) / 50.0)), kPi));
  return poses;
}

/// Largest height difference of pose pairs closer than `xy_m` in x-y and more than 60 m apart along the
/// path (a revisit), metres.
double worst_revisit_height_difference(const io::Poses& poses, double xy_m) {
  const std::vector<double> along = distance_along(poses);
  double worst = 0.0;
  for (std::size_t j = 0; j < poses.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      const Eigen::Vector3d d = poses[j].translation() - poses[i].translation();
      if (along[j] - along[i] > 60.0 && d.head<2>().norm() < xy_m) worst = std::max(worst, std::abs(d.z()));
    }
  return worst;
}

TEST(HeightReconcile, AReturnAtAnotherHeightIsBroughtToOneHeightSmoothly) {
  const io::Poses poses = out_and_back(2.5);
  ASSERT_GT(worst_revisit_height_difference(poses, 8.0), 2.0);
  const WorldOptions world;
  const HeightReconciliation r = reconcile_heights(poses, ground_pass_options(world));
  EXPECT_GT(r.conflicts, 0u);
  EXPECT_EQ(r.conflicts_left, 0u);
  EXPECT_GT(r.largest_correction_m, 1.0);
  // The revisit agrees within the rule's 0.15 m; one world, one ground.
  EXPECT_LT(worst_revisit_height_difference(r.T_world_lidar, 8.0), 0.15);
  EXPECT_EQ(layout_world(r.T_world_lidar, world, 1).grounds.size(), 1u);
  EXPECT_EQ(layout_world(poses, world, 1).grounds.size(), 2u);
  // Only the heights move, and smoothly: at most 5 cm per metre driven (the drop itself was 2.5 m in 50 m).
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(r.T_world_lidar[i].translation().head<2>(), poses[i].translation().head<2>());
    EXPECT_TRUE(r.T_world_lidar[i].linear() == poses[i].linear());
    if (i == 0) continue;
    const double change = (r.T_world_lidar[i].translation().z() - poses[i].translation().z()) -
                          (r.T_world_lidar[i - 1].translation().z() - poses[i - 1].translation().z());
    EXPECT_LT(std::abs(change), 0.05) << "pose " << i;
  }
}

TEST(HeightReconcile, ATrajectoryWithoutConflictsIsReturnedUnchanged) {
  const io::Poses poses = out_and_back(0.0);
  const HeightReconciliation r = reconcile_heights(poses, ground_pass_options(WorldOptions{}));
  EXPECT_EQ(r.conflicts, 0u);
  EXPECT_EQ(r.largest_correction_m, 0.0);
  for (std::size_t i = 0; i < poses.size(); ++i)
    EXPECT_TRUE(r.T_world_lidar[i].matrix() == poses[i].matrix());
}

/// KITTI's own ground truth: after the reconciliation every revisit (pose j within 3 m in x-y of a pose i
/// driven more than 60 m before) is its mounting height above the ground of i's pass (within the issue's
/// 0.3 m), so that the scans a loop closure compares see one ground; before it, up to 6 m off (08).
void expect_consistent_revisits(const std::string& sequence) {
  const std::string path = std::string(TOPOMAP_SHARED_DIR) + "/data/kitti/poses/" + sequence + ".txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (../shared absent)";
  const io::Poses all = io::read_kitti_poses(path);
  const io::Poses poses = kitti_trajectory(path, kitti00_calibration().T_cam0_velo, 0, all.size());
  const SimulationOptions options;
  const HeightReconciliation r = reconcile_heights(poses, ground_pass_options(options.world));
  const World world = simulated_world(r.T_world_lidar, options);
  const std::vector<double> along = distance_along(r.T_world_lidar);
  double worst = 0.0;
  std::size_t revisits = 0;
  for (std::size_t j = 0; j < poses.size(); ++j) {
    const Eigen::Vector3d pj = r.T_world_lidar[j].translation();
    for (std::size_t i = 0; i < j; ++i) {
      const Eigen::Vector3d pi = r.T_world_lidar[i].translation();
      if (!(along[j] - along[i] > 60.0 && (pj - pi).head<2>().norm() < 3.0)) continue;
      const auto ground = world.grounds.at(world.ground_of_pose.at(i)).height_at(pj.x(), pj.y());
      ASSERT_TRUE(ground) << sequence << ": no ground of frame " << i << "'s pass under frame " << j;
      const double error = std::abs(pj.z() - *ground - options.world.sensor_height);
      worst = std::max(worst, error);
      ++revisits;
    }
  }
  std::cout << "KITTI " << sequence << ": " << r.conflicts << " pairs in conflict, " << r.conflicts_left
            << " left, largest correction " << r.largest_correction_m << " m; " << world.grounds.size()
            << " ground passes; " << revisits << " revisit pairs, worst height error " << worst << " m\n";
  EXPECT_LT(worst, 0.3);
}

TEST(HeightReconcile, KittiRevisitsAgreeInHeight00) {
  expect_consistent_revisits("00");
}
TEST(HeightReconcile, KittiRevisitsAgreeInHeight08) {
  expect_consistent_revisits("08");
}

}  // namespace
}  // namespace topomap::simulate
