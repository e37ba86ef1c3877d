// The ground per pass: a trajectory that comes back to a place at another height gets a ground of its own
// there, so that the sensor is its mounting height above the ground on every frame (KITTI 00, 05 and 08
// too), and a scan sees only the ground of its own pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "tests/simulate/yaw_pose.hpp"
#include "tools/simulate/ground_passes.hpp"
#include "tools/simulate/height_reconcile.hpp"
#include "tools/simulate/lidar.hpp"
#include "tools/simulate/simulator.hpp"
#include "tools/simulate/trajectory.hpp"
#include "tools/simulate/world_layout.hpp"

namespace topomap::simulate {
namespace {

constexpr double kMountTolerance = 0.3;  // metres: the bound on the height above the ground

/// Out along +x at z = 0 for 200 m, a U-turn of radius `turn_radius`, and back along -x, 6 m beside the
/// way out and from 50 m after the turn `drop` metres lower (ground truth drifting in height), 1 m/frame.
io::Poses out_and_back(double drop, double turn_radius = 3.0) {
  io::Poses poses;
  for (int i = 0; i <= 200; ++i) poses.push_back(yaw_pose(i, 0.0, 0.0, 0.0));
  constexpr double kPi = 3.14159265358979323846;
  const int turn_steps = static_cast<int>(std::ceil(kPi * turn_radius));
  for (int k = 1; k < turn_steps; ++k) {
    const double a = kPi * k / turn_steps;  // half a circle, the height going down linearly
    poses.push_back(yaw_pose(200.0 + turn_radius * std::sin(a), turn_radius * (1.0 - std::cos(a)),
                             -drop * k / turn_steps, a));
  }
  // The descent goes on along the first 50 m back (5 % for a 2.5 m drop), a slope on either pass.
  for (int i = 200; i >= 0; --i)
    poses.push_back(
        yaw_pose(i, 2.0 * turn_radius, -drop * (0.2 + 0.8 * std::min(1.0, (200 - i) / 50.0)), kPi));
  return poses;
}

/// Sensor height above the ground of its own pass, per pose (NaN where that ground is absent).
std::vector<double> heights_above_ground(const World& world, const io::Poses& poses) {
  std::vector<double> out;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d p = poses[i].translation();
    const auto ground = world.grounds.at(world.ground_of_pose.at(i)).height_at(p.x(), p.y());
    out.push_back(ground ? p.z() - *ground : std::nan(""));
  }
  return out;
}

TEST(GroundPasses, AReturnAtAnotherHeightIsASecondPassWithItsOwnGround) {
  const io::Poses poses = out_and_back(2.5);
  const WorldOptions options;
  const World world = layout_world(poses, options, 1);
  // Frame 49 goes out at x = 49 m; the frame 50 before the last comes back there 2.5 m lower.
  const std::uint32_t out_pass = world.ground_of_pose[49];
  const std::uint32_t back_pass = world.ground_of_pose[poses.size() - 50];
  EXPECT_EQ(out_pass, 0u);
  EXPECT_NE(back_pass, out_pass);
  EXPECT_GE(world.grounds.size(), 2u);
  const std::vector<double> heights = heights_above_ground(world, poses);
  for (std::size_t i = 0; i < poses.size(); ++i)
    EXPECT_NEAR(heights[i], options.sensor_height, kMountTolerance) << "frame " << i;
  // The way back is 6 m beside the way out: there the first pass's ground is 2.5 m higher.
  const Eigen::Vector3d back = poses[poses.size() - 50].translation();
  EXPECT_NEAR(*world.grounds[out_pass].height_at(back.x(), 0.0) -
                  *world.grounds[back_pass].height_at(back.x(), back.y()),
              2.5, kMountTolerance);
}

TEST(GroundPasses, AReturnAtTheSameHeightOrASlopeStaysOnePass) {
  const WorldOptions options;
  EXPECT_EQ(layout_world(out_and_back(0.0), options, 1).grounds.size(), 1u);
  // A 5 % grade over 400 m: 20 m of height, but never two heights at one place.
  io::Poses slope;
  for (int i = 0; i <= 400; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(i, 0.0, 0.05 * i);
    slope.push_back(T);
  }
  EXPECT_EQ(layout_world(slope, options, 1).grounds.size(), 1u);
}

/// Fraction of the returns of a scan from `T` through `mesh` that land between the two roads of
/// out_and_back (world y in 0.5-5.5 m, within 12 m of the sensor: no object stands there) and lie within
/// 0.15 m of lidar-frame height `z`.
double fraction_between_roads_at(const Bvh& mesh, const Eigen::Isometry3d& T, double z) {
  const LidarModel vlp = LidarModel::vlp16();
  Rng rng(1);
  const io::PointCloud scan = cast_scan(mesh, vlp, vlp.ray_directions(), T, rng);
  std::size_t between = 0, at_z = 0;
  for (const Eigen::Vector3d& p : scan.points) {
    const Eigen::Vector3d world = T * p;
    if (p.head<2>().norm() > 12.0 || world.y() < 0.5 || world.y() > 5.5) continue;
    ++between;
    if (std::abs(p.z() - z) < 0.15) ++at_z;
  }
  EXPECT_GT(between, 200u);
  return static_cast<double>(at_z) / static_cast<double>(std::max<std::size_t>(between, 1));
}

TEST(GroundPasses, AScanOfTheLowerPassSeesItsOwnGroundNotTheUpperOne) {
  const io::Poses poses = out_and_back(2.5);
  SimulationOptions options;
  const World world = simulated_world(poses, options);
  const std::size_t frame = poses.size() - 50;  // on the way back, the first pass's road 6 m to its side
  const std::uint32_t out_pass = world.ground_of_pose[49], back_pass = world.ground_of_pose[frame];
  ASSERT_NE(back_pass, out_pass);
  const double mount = options.world.sensor_height;
  EXPECT_GT(fraction_between_roads_at(world_mesh(world, back_pass), poses[frame], -mount), 0.99);
  // Through the first pass's ground (what one heightfield for both passes did) the sensor is below the
  // ground, which hangs 2.5 - 1.73 m above it.
  EXPECT_GT(fraction_between_roads_at(world_mesh(world, out_pass), poses[frame], 2.5 - mount), 0.9);
  EXPECT_THROW(world_mesh(world, world.grounds.size()), std::out_of_range);
}

/// The check on KITTI's own ground truth, as `topomap simulate` uses it (heights reconciled,
/// height_reconcile.hpp): every frame within 0.3 m of the mounting height.
void expect_mount_height_on_every_frame(const std::string& sequence) {
  const std::string path = std::string(TOPOMAP_SHARED_DIR) + "/data/kitti/poses/" + sequence + ".txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (../shared absent)";
  const io::Poses all = io::read_kitti_poses(path);
  SimulationOptions options;  // the world `topomap simulate` lays out (VLP-16: ground radius 110 m)
  const io::Poses poses =
      reconcile_heights(kitti_trajectory(path, kitti00_calibration().T_cam0_velo, 0, all.size()),
                        ground_pass_options(options.world))
          .T_world_lidar;
  const World world = simulated_world(poses, options);
  const std::vector<double> heights = heights_above_ground(world, poses);
  std::size_t off = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double error = std::isnan(heights[i]) ? 1e9 : std::abs(heights[i] - options.world.sensor_height);
    worst = std::max(worst, error);
    if (error > kMountTolerance && ++off <= 5)
      ADD_FAILURE() << sequence << " frame " << i << ": " << heights[i];
  }
  EXPECT_EQ(off, 0u) << sequence << ": frames more than " << kMountTolerance << " m off (worst " << worst
                     << " m)";
  std::cout << "KITTI " << sequence << ": " << poses.size() << " frames, " << world.grounds.size()
            << " ground passes, worst height error " << worst << " m\n";
}

TEST(KittiGround, SensorIsAtItsMountHeightOnEveryFrameOf00) {
  expect_mount_height_on_every_frame("00");
}
TEST(KittiGround, SensorIsAtItsMountHeightOnEveryFrameOf05) {
  expect_mount_height_on_every_frame("05");
}
TEST(KittiGround, SensorIsAtItsMountHeightOnEveryFrameOf08) {
  expect_mount_height_on_every_frame("08");
}

}  // namespace
}  // namespace topomap::simulate
