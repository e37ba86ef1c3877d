// Correlative matching finds an alignment that an initial guess misses by many metres and degrees.
#include "mapping/place/correlative_match.hpp"

#include <gtest/gtest.h>

#include <random>

namespace topomap::mapping {
namespace {

/// An irregular set of building walls and poles around the origin (sensor frame, metres).
std::vector<Eigen::Vector3d> place(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int wall = 0; wall < 14; ++wall) {
    const double ay = -40 + 80 * u(rng), ax = -40 + 80 * u(rng);  // a fixed order of draws
    const Eigen::Vector2d a(ax, ay);
    const double angle = M_PI * u(rng), length = 5 + 15 * u(rng);
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    for (double s = 0; s < length; s += 0.2)
      for (double z = -1.0; z < 2.5; z += 0.5) points.emplace_back(a.x() + s * d.x(), a.y() + s * d.y(), z);
  }
  for (int pole = 0; pole < 30; ++pole) {
    const double x = -35 + 70 * u(rng), y = -35 + 70 * u(rng);
    for (double z = -1.0; z < 2.5; z += 0.1) points.emplace_back(x, y, z);
  }
  for (double x = -40; x < 40; x += 0.5)  // ground, which the height band must ignore
    for (double y = -40; y < 40; y += 0.5) points.emplace_back(x, y, -1.73);
  return points;
}

TEST(CorrelativeMatch, RecoversALargeOffset) {
  const auto target = place(11);
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  T_target_source.rotate(Eigen::AngleAxisd(0.07, Eigen::Vector3d::UnitZ()));
  T_target_source.translation() = Eigen::Vector3d(2.0, -1.5, 0.0);
  std::vector<Eigen::Vector3d> source;
  for (const auto& p : target) source.push_back(T_target_source.inverse() * p);
  // The guess is 12 m and 4 degrees off, as odometry drift leaves it at a loop.
  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  guess.translation() = Eigen::Vector3d(-8.0, 7.0, 0.0);
  CorrelativeOptions options;
  options.search_xy = 16.0;
  options.search_yaw = 0.15;
  const CorrelativeResult r = correlative_match(source, target, guess, options);
  EXPECT_LT((r.T_target_source.translation() - T_target_source.translation()).norm(), 0.6);
  EXPECT_LT(Eigen::AngleAxisd(r.T_target_source.linear().transpose() * T_target_source.linear()).angle(),
            0.03);
  EXPECT_GT(r.score, 0.7);
}

TEST(CorrelativeMatch, DifferentPlacesScoreLow) {
  const auto a = place(11), b = place(12);
  CorrelativeOptions options;
  options.search_xy = 10.0;
  const CorrelativeResult r = correlative_match(a, b, Eigen::Isometry3d::Identity(), options);
  EXPECT_LT(r.score, 0.5);
}

}  // namespace
}  // namespace topomap::mapping
