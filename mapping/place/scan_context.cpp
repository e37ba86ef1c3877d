#include "mapping/place/scan_context.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "polytope/azimuth_sectors.hpp"

namespace topomap::mapping {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
}

ScanContext make_scan_context(const std::vector<Eigen::Vector3d>& points_local,
                              const ScanContextOptions& options) {
  if (options.rings < 1 || options.sectors < 1 || !(options.max_range > 0.0))
    throw std::invalid_argument("scan context: rings, sectors and max_range must be positive");
  ScanContext sc;
  sc.rings = options.rings;
  sc.sectors = options.sectors;
  const auto n_rings = static_cast<std::size_t>(sc.rings);
  const auto n_sectors = static_cast<std::size_t>(sc.sectors);
  sc.bins.assign(n_rings * n_sectors, 0.0f);
  const double ring_width = options.max_range / sc.rings;
  const polytope::AzimuthSectors sectors(sc.sectors, 0.0);  // sector k: azimuths [k, k + 1) x 2 pi / n
  const double max_range_squared = options.max_range * options.max_range;
  for (const Eigen::Vector3d& p : points_local) {
    if (!p.allFinite()) continue;
    const double range_squared = p.x() * p.x() + p.y() * p.y();  // lidar ranges: no overflow to guard
    if (range_squared >= max_range_squared) continue;
    const double height = p.z() + options.sensor_height;
    if (height < options.ground_clearance) continue;
    const auto ring = std::min(n_rings - 1, static_cast<std::size_t>(std::sqrt(range_squared) / ring_width));
    const auto sector = static_cast<std::size_t>(sectors.sector(p.x(), p.y()));
    float& bin = sc.bins[sector * n_rings + ring];
    bin = std::max(bin, static_cast<float>(height));
  }
  sc.ring_key.assign(n_rings, 0.0f);
  sc.column_norm.assign(n_sectors, 0.0f);
  for (std::size_t s = 0; s < n_sectors; ++s) {
    double norm2 = 0.0;
    for (std::size_t r = 0; r < n_rings; ++r) {
      const float v = sc.bins[s * n_rings + r];
      norm2 += static_cast<double>(v) * v;
      if (v > 0.0f) sc.ring_key[r] += 1.0f;
    }
    sc.column_norm[s] = static_cast<float>(std::sqrt(norm2));
  }
  for (float& k : sc.ring_key) k /= static_cast<float>(sc.sectors);
  return sc;
}

ScanContextMatch compare_scan_contexts(const ScanContext& query, const ScanContext& candidate) {
  if (query.rings != candidate.rings || query.sectors != candidate.sectors)
    throw std::invalid_argument("scan context: descriptors of different dimensions compared");
  ScanContextMatch best;
  const int n = query.sectors;
  const auto rings = static_cast<std::size_t>(query.rings);
  const int min_columns = std::max(1, n / 4);
  for (int shift = 0; shift < n; ++shift) {
    double sum = 0.0;
    int columns = 0;
    for (int j = 0; j < n; ++j) {
      const int k = (j + shift) % n;
      const float na = query.column_norm[static_cast<std::size_t>(j)];
      const float nb = candidate.column_norm[static_cast<std::size_t>(k)];
      if (na <= 0.0f || nb <= 0.0f) continue;
      const float* a = &query.bins[static_cast<std::size_t>(j) * rings];
      const float* b = &candidate.bins[static_cast<std::size_t>(k) * rings];
      double dot = 0.0;
      for (std::size_t r = 0; r < rings; ++r) dot += static_cast<double>(a[r]) * b[r];
      sum += 1.0 - dot / (static_cast<double>(na) * nb);
      ++columns;
    }
    if (columns < min_columns) continue;
    const double distance = sum / columns;
    if (distance < best.distance) {
      best.distance = distance;
      best.shift = shift;
    }
  }
  // Sector j of the query (azimuth j * width in its frame) is sector j + shift of the candidate: a
  // direction's azimuth grows by shift * width from the query's frame to the candidate's.
  double yaw = best.shift * kTwoPi / n;
  if (yaw > 0.5 * kTwoPi) yaw -= kTwoPi;
  best.yaw = yaw;
  return best;
}

}  // namespace topomap::mapping
