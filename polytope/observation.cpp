#include "polytope/observation.hpp"

#include "polytope/azimuth_sectors.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace topomap::polytope {

Observation observe(const std::vector<Eigen::Vector3d>& points_input, const Eigen::Vector3d& query,
                    double near_range_m) {
  std::array<bool, kAzimuthSectors> seen{};
  int covered = 0;
  Observation out;
  const double near_squared = near_range_m * near_range_m;
  // Sector k: azimuths [-pi + k 10 deg, -pi + (k + 1) 10 deg).
  static const AzimuthSectors sectors(kAzimuthSectors, -3.14159265358979323846);
  for (const Eigen::Vector3d& p : points_input) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d d = p - query;
    if (d.squaredNorm() <= near_squared) continue;
    ++out.points;
    // Once every sector holds a point the rest only count (a scan in sweep order covers them all within
    // its first turn).
    if (covered == kAzimuthSectors || (d.x() == 0.0 && d.y() == 0.0)) continue;  // above/below: no azimuth
    bool& sector_seen = seen[static_cast<std::size_t>(sectors.sector(d.x(), d.y()))];
    covered += sector_seen ? 0 : 1;
    sector_seen = true;
  }
  out.azimuth_coverage = static_cast<double>(covered) / kAzimuthSectors;
  return out;
}

std::string why_unobserved(const Observation& seen, const ObservationRule& rule) {
  if (!(rule.min_azimuth_coverage >= 0.0 && rule.min_azimuth_coverage <= 1.0))
    throw std::invalid_argument("minimum azimuth coverage must be in [0, 1]");
  if (!(rule.near_range_m >= 0.0 && std::isfinite(rule.near_range_m)))
    throw std::invalid_argument("near range must be a finite distance >= 0 m");
  std::ostringstream why;
  if (seen.points < rule.min_points) {
    why << seen.points << " points farther than " << rule.near_range_m << " m from the sensor (at least "
        << rule.min_points << " needed)";
  } else if (seen.azimuth_coverage < rule.min_azimuth_coverage) {
    why << "points in only " << std::lround(seen.azimuth_coverage * kAzimuthSectors) << " of "
        << kAzimuthSectors << " 10-degree azimuth sectors (at least "
        << std::ceil(rule.min_azimuth_coverage * kAzimuthSectors) << " needed)";
  }
  return why.str();
}

}  // namespace topomap::polytope
