// AzimuthSectors gives the sectors atan2 gives, without atan2: on random directions for several sector
// counts and origins, at the axes and the +-pi cut, and for (0, 0).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "polytope/azimuth_sectors.hpp"

namespace topomap::polytope {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The reference: floor((azimuth - first) / width) with the azimuth brought into [first, first + 2 pi).
int atan2_sector(double x, double y, int count, double first) {
  double turns = (std::atan2(y, x) - first) / (2.0 * kPi);
  turns -= std::floor(turns);
  return std::min(count - 1, static_cast<int>(turns * count));
}

/// Radians from (x, y)'s azimuth to the nearest sector boundary.
double to_boundary(double x, double y, int count, double first) {
  const double width = 2.0 * kPi / count;
  double offset = std::fmod(std::atan2(y, x) - first, width);
  if (offset < 0.0) offset += width;
  return std::min(offset, width - offset);
}

TEST(AzimuthSectors, AgreesWithAtan2AwayFromTheBoundaries) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (const int count : {1, 7, 36, 60, 720, AzimuthSectors::kMaxSectors})
    for (const double first : {-kPi, 0.0, 0.3, -2.0}) {
      const AzimuthSectors sectors(count, first);
      int compared = 0;
      for (int i = 0; i < 20000; ++i) {
        const double x = normal(rng) * 10.0, y = normal(rng) * 10.0;
        if (to_boundary(x, y, count, first) < 1e-9) continue;  // rounding decides there
        ASSERT_EQ(sectors.sector(x, y), atan2_sector(x, y, count, first))
            << "count " << count << " first " << first << " at (" << x << ", " << y << ")";
        ++compared;
      }
      EXPECT_GT(compared, 19000);
    }
}

TEST(AzimuthSectors, JustPastTheAxesTheCutAndAtTheOrigin) {
  // A direction exactly on a boundary goes either way by rounding; 1e-9 rad past one it does not.
  const AzimuthSectors from_minus_pi(36, -kPi), from_zero(60, 0.0);
  // 10-degree sectors from -pi: azimuth 0 starts sector 18, pi / 2 sector 27, -pi / 2 sector 9.
  EXPECT_EQ(from_minus_pi.sector(1.0, 1e-9), 18);
  EXPECT_EQ(from_minus_pi.sector(-1e-9, 1.0), 27);
  EXPECT_EQ(from_minus_pi.sector(1e-9, -1.0), 9);
  EXPECT_EQ(from_minus_pi.sector(-1.0, 1e-9), 35);  // just below +pi
  EXPECT_EQ(from_minus_pi.sector(-1.0, -1e-9), 0);  // just above -pi
  EXPECT_EQ(from_zero.sector(1.0, 1e-9), 0);
  EXPECT_EQ(from_zero.sector(1.0, -1e-9), 59);  // just below 2 pi
  EXPECT_EQ(from_zero.sector(-1.0, -1e-9), 30);
  EXPECT_EQ(from_zero.sector(0.0, 0.0), 0);  // as atan2(0, 0) = 0
  EXPECT_EQ(from_minus_pi.sector(0.0, 0.0), 18);
}

TEST(AzimuthSectors, CountsOutsideTheResolvedRangeAreRefused) {
  EXPECT_THROW(AzimuthSectors(0, 0.0), std::invalid_argument);
  EXPECT_THROW(AzimuthSectors(AzimuthSectors::kMaxSectors + 1, 0.0), std::invalid_argument);
}

TEST(AzimuthSectors, PseudoAngleIncreasesWithTheAzimuth) {
  double previous = -3.0;
  for (int k = -1800; k <= 1800; ++k) {
    const double a = k * kPi / 1800.0;
    const double p = AzimuthSectors::pseudo_angle(std::cos(a), k == 1800 ? 0.0 : std::sin(a));
    EXPECT_GT(p, previous) << "azimuth " << a;
    EXPECT_GE(p, -2.0);
    EXPECT_LE(p, 2.0);
    previous = p;
  }
}

}  // namespace
}  // namespace topomap::polytope
