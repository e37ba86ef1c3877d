#include "polytope/split.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "polytope/clip_volume.hpp"
#include "polytope/covers.hpp"

namespace topomap::polytope {

namespace {
/// A split is kept when it grows the polytope by more than this fraction of its volume (the turning's rule:
/// smaller gains are the intersections' rounding).
constexpr double kMinSplitGain = 1e-9;
}  // namespace

int split_planes(Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
                 const std::vector<PointRef>& refs, const std::vector<int>& subset,
                 const Ellipsoid& ellipsoid, double tolerance, double min_offset, std::size_t max_planes) {
  thread_local std::vector<std::uint16_t> covers;
  if (!count_covers(planes, points_local, subset, tolerance, covers)) return 0;
  thread_local PlaneSwapVolume volumes;
  if (!volumes.assign(planes)) return 0;
  double volume = volumes.volume_m3();  // m^3, what the gains are compared with
  std::vector<int> order(planes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return planes[a].offset < planes[b].offset; });
  thread_local std::vector<int> lone;
  int split = 0;
  for (int j : order) {
    const Plane p = planes[static_cast<std::size_t>(j)];
    if (p.source.kind == PlaneSource::Kind::box) continue;
    lone.clear();
    for (std::size_t k = 0; k < subset.size(); ++k)
      if (covers[k] == 1 && keeps_out(p, points_local[static_cast<std::size_t>(subset[k])], tolerance))
        lone.push_back(subset[k]);
    if (lone.empty()) continue;  // the turning drops such a plane
    const Planes added = separating_planes(ellipsoid, points_local, refs, lone, min_offset, {}, tolerance);
    if (added.empty() || added.size() > max_planes) continue;
    const double gain = volumes.gain_m3(static_cast<std::size_t>(j), added, kMinSplitGain * volume);
    if (!(gain > kMinSplitGain * volume)) continue;
    recount_covers(p, added.data(), added.size(), points_local, subset, tolerance, covers);
    volume += gain;
    volumes.replace(static_cast<std::size_t>(j), added);
    planes[static_cast<std::size_t>(j)] = added.front();
    planes.insert(planes.end(), added.begin() + 1, added.end());
    ++split;
  }
  return split;
}

}  // namespace topomap::polytope
