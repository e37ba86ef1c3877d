// Ground-truth surface samples: on the surfaces, covering them at the stated spacing, readable as PLY.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/cloud_file.hpp"
#include "tools/simulate/rng.hpp"
#include "tools/simulate/surface_samples.hpp"

namespace topomap::simulate {
namespace {

constexpr double kSpacing = 0.25;

/// Flat ground at z = -1.73 over [-50, 50]^2 and one building 10 x 6 x 8 m at (20, 10), buried 0.5 m.
World box_on_flat_ground() {
  World world;
  GroundHeightfield ground(Eigen::Vector2d(-50, -50), 2.0, 50, 50);
  for (int iy = 0; iy <= 50; ++iy)
    for (int ix = 0; ix <= 50; ++ix) ground.set_vertex_height(ix, iy, -1.73);
  for (int iy = 0; iy < 50; ++iy)
    for (int ix = 0; ix < 50; ++ix) ground.set_cell_present(ix, iy, true);
  world.grounds = {ground};
  world.ground_begin_along = {0.0};
  world.ground_of_pose = {0};
  world.boxes.push_back(
      {SurfaceLabel::building, Eigen::Vector2d(20, 10), Eigen::Vector3d(10, 6, 8.5), 0.0, -2.23});
  return world;
}

/// Distance from p to the surface of the axis-aligned box [lo, hi].
double distance_to_box_surface(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                               const Eigen::Vector3d& hi) {
  const Eigen::Vector3d outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  if (outside.norm() > 0.0) return outside.norm();
  return std::min((p - lo).minCoeff(), (hi - p).minCoeff());
}

class BoxSamples : public ::testing::Test {
 protected:
  World world = box_on_flat_ground();
  io::Poses path = io::Poses(1, Eigen::Isometry3d::Identity());
  SurfaceSamples samples = sample_surface(world, path, kSpacing, 10.0);
  Eigen::Vector3d lo{15, 7, -2.23};
  Eigen::Vector3d hi{25, 13, 6.27};
};

TEST_F(BoxSamples, BuildingSamplesLieOnItsVisibleSurface) {
  std::size_t on_building = 0;
  for (std::size_t i = 0; i < samples.points.size(); ++i) {
    if (samples.labels[i] != SurfaceLabel::building) continue;
    ++on_building;
    ASSERT_LT(distance_to_box_surface(samples.points[i], lo, hi), 1e-9);
    ASSERT_GE(samples.points[i].z(), -1.73);
  }
  // Four walls 8 m above the ground plus the roof, one sample per spacing^2 (0.5 m buried walls dropped).
  const double area = 2 * (10 + 6) * 8.0 + 10 * 6;
  EXPECT_NEAR(static_cast<double>(on_building), area / (kSpacing * kSpacing),
              0.05 * area / (kSpacing * kSpacing));
}

TEST_F(BoxSamples, EveryPointOfTheWallsIsWithinHalfACellDiagonalOfASample) {
  Rng rng(3);
  for (int k = 0; k < 300; ++k) {
    // A random point on the wall facing -y (y = 7), above the ground.
    const Eigen::Vector3d probe(rng.uniform(15, 25), 7.0, rng.uniform(-1.6, 6.27));
    double nearest = 1e9;
    for (std::size_t i = 0; i < samples.points.size(); ++i) {
      if (samples.labels[i] == SurfaceLabel::building)
        nearest = std::min(nearest, (samples.points[i] - probe).norm());
    }
    ASSERT_LE(nearest, kSpacing / std::sqrt(2.0) + 1e-9) << probe.transpose();
  }
}

TEST_F(BoxSamples, GroundIsSampledOnlyNearThePathAndAtItsHeight) {
  std::size_t ground = 0;
  for (std::size_t i = 0; i < samples.points.size(); ++i) {
    if (samples.labels[i] != SurfaceLabel::ground) continue;
    ++ground;
    ASSERT_NEAR(samples.points[i].z(), -1.73, 1e-9);
    // Whole 2 m cells within 10 m are taken: no sample beyond 10 m + a cell diagonal.
    ASSERT_LT(samples.points[i].head<2>().norm(), 10.0 + 2.0 * std::sqrt(2.0));
  }
  EXPECT_GT(static_cast<double>(ground), 3.14159 * 100.0 / (kSpacing * kSpacing));
}

TEST_F(BoxSamples, PlyFileReadsBackThroughIo) {
  const std::string file = (std::filesystem::temp_directory_path() / "topomap_test_surface.ply").string();
  write_surface_ply(file, samples);
  const io::PointCloud cloud = io::read_cloud(file);
  ASSERT_EQ(cloud.points.size(), samples.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); i += 97) {
    ASSERT_LT((cloud.points[i] - samples.points[i]).norm(), 1e-5) << i;
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace topomap::simulate
