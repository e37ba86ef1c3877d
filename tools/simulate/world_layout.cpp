#include "tools/simulate/world_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/simulate/ground_passes.hpp"
#include "tools/simulate/path_samples.hpp"
#include "tools/simulate/rng.hpp"
#include "tools/simulate/trajectory.hpp"

namespace topomap::simulate {

namespace {

constexpr double kStep = 1.0;  // path sampling for the layout, metres

/// Places objects one at a time, refusing those that would stand on the road, off the ground or on another.
class Placer {
 public:
  Placer(const World& world, const std::vector<PathSample>& path, const WorldOptions& options)
      : world_(world), index_(path, 10.0), options_(options) {}

  /// Lowest ground of any pass under the footprint (corners and centre), so that the object reaches below
  /// every pass's ground; nothing when part of it has no ground of pass `pass` (the one it stands on).
  std::optional<double> lowest_ground(const Footprint& f, std::uint32_t pass) const {
    double lowest = std::numeric_limits<double>::infinity();
    auto points = f.corners();
    for (const Eigen::Vector2d& p : {points[0], points[1], points[2], points[3], f.center}) {
      if (!world_.grounds[pass].height_at(p.x(), p.y())) return std::nullopt;
      lowest = std::min(lowest, *lowest_ground_at(world_.grounds, p.x(), p.y()));
    }
    return lowest;
  }

  bool try_place(const Footprint& f, double clearance, std::uint32_t pass) {
    if (index_.distance_to_path(f, clearance) < clearance) return false;
    if (!lowest_ground(f, pass)) return false;
    for (const Footprint& other : placed_) {
      if (f.overlaps(other, options_.object_gap)) return false;
    }
    placed_.push_back(f);
    return true;
  }

 private:
  const World& world_;
  PathIndex index_;
  const WorldOptions& options_;
  std::vector<Footprint> placed_;
};

Footprint beside(const PathSample& at, double side, double offset, double along, double across) {
  Footprint f;
  f.center = at.position.head<2>() + side * offset * at.left();
  f.half_size = Eigen::Vector2d(0.5 * along, 0.5 * across);
  f.yaw = std::atan2(at.tangent.y(), at.tangent.x());
  return f;
}

/// Everything a proposal needs: where objects may go and where they are recorded. An object stands on the
/// ground of the pass whose path sample proposed it.
struct Site {
  Placer& placer;
  World& world;
  const WorldOptions& options;
  std::uint32_t pass_of(const PathSample& at) const {
    const auto& begin = world.ground_begin_along;
    return static_cast<std::uint32_t>(std::upper_bound(begin.begin(), begin.end(), at.along) - begin.begin() -
                                      1);
  }
  double ground_at(const Eigen::Vector2d& xy, std::uint32_t pass) const {
    return *world.grounds[pass].height_at(xy.x(), xy.y());
  }
  /// Lowest ground of any pass at xy (where the object's own pass has ground, so there is one).
  double lowest_at(const Eigen::Vector2d& xy) const {
    return *lowest_ground_at(world.grounds, xy.x(), xy.y());
  }
};

/// A row of buildings set back from the road, with occasional open lots.
double building_spacing(Rng& r) {
  return r.chance(0.15) ? r.uniform(25.0, 45.0) : r.uniform(12.0, 28.0);
}
void propose_building(const PathSample& at, double side, Rng& r, Site& site) {
  const double along = r.uniform(10.0, 26.0), across = r.uniform(8.0, 20.0);
  const double height = r.uniform(4.0, 20.0);
  const Footprint f = beside(at, side, r.uniform(9.0, 14.0) + 0.5 * across, along, across);
  const std::uint32_t pass = site.pass_of(at);
  if (!site.placer.try_place(f, site.options.building_clearance, pass)) return;
  const double base = *site.placer.lowest_ground(f, pass) - 0.5;
  site.world.boxes.push_back({SurfaceLabel::building, f.center,
                              Eigen::Vector3d(along, across, height + site.ground_at(f.center, pass) - base),
                              f.yaw, base});
}

/// Cars parked at the kerb.
double car_spacing(Rng& r) {
  return r.uniform(6.0, 14.0);
}
void propose_car(const PathSample& at, double side, Rng& r, Site& site) {
  if (!r.chance(0.35)) return;
  const Footprint f = beside(at, side, r.uniform(3.6, 4.2), 4.4, 1.8);
  const std::uint32_t pass = site.pass_of(at);
  if (!site.placer.try_place(f, site.options.verge_clearance - 0.9, pass)) return;
  const double base = *site.placer.lowest_ground(f, pass) - 0.2;
  site.world.boxes.push_back({SurfaceLabel::car, f.center,
                              Eigen::Vector3d(4.4, 1.8, 1.5 + site.ground_at(f.center, pass) - base), f.yaw,
                              base});
}

/// Street lights and sign posts on the verge.
double pole_spacing(Rng& r) {
  return r.uniform(18.0, 35.0);
}
void propose_pole(const PathSample& at, double side, Rng& r, Site& site) {
  const double radius = r.uniform(0.08, 0.2);
  const Footprint f = beside(at, side, r.uniform(4.5, 6.0), 2 * radius, 2 * radius);
  const std::uint32_t pass = site.pass_of(at);
  if (!site.placer.try_place(f, site.options.verge_clearance, pass)) return;
  const double base = site.lowest_at(f.center) - 0.3;
  const double top = site.ground_at(f.center, pass) + r.uniform(4.0, 9.0);
  site.world.poles.push_back({f.center, radius, top - base, base});
}

/// Trees behind the verge, crowns clear of the road.
double tree_spacing(Rng& r) {
  return r.uniform(5.0, 12.0);
}
void propose_tree(const PathSample& at, double side, Rng& r, Site& site) {
  if (!r.chance(0.6)) return;
  const double crown = r.uniform(1.5, 3.0);
  const Footprint f = beside(at, side, r.uniform(5.5, 8.0) + crown, 2 * crown, 2 * crown);
  const std::uint32_t pass = site.pass_of(at);
  if (!site.placer.try_place(f, site.options.verge_clearance, pass)) return;
  const double trunk_radius = r.uniform(0.15, 0.3);
  // The crown centre stands crown + 1.5-3.5 m above the ground of its pass; the trunk reaches below all.
  const double crown_z = site.ground_at(f.center, pass) + crown + r.uniform(1.5, 3.5);
  const double base = site.lowest_at(f.center) - 0.3;
  site.world.trees.push_back({f.center, trunk_radius, crown_z - base, crown, base});
}

using Spacing = double (*)(Rng&);
using Propose = void (*)(const PathSample&, double, Rng&, Site&);

/// Walks along one side of the path (side = +1 left, -1 right), proposing an object at distances drawn by
/// `spacing`.
void walk_side(const std::vector<PathSample>& path, double side, Rng rng, Spacing spacing, Propose propose,
               Site& site) {
  for (double s = rng.uniform(0.0, 10.0); s < static_cast<double>(path.size()) * kStep; s += spacing(rng)) {
    propose(path[static_cast<std::size_t>(s / kStep)], side, rng, site);
  }
}

}  // namespace

GroundPassOptions ground_pass_options(const WorldOptions& options) {
  GroundPassOptions ground_options;
  ground_options.sensor_height = options.sensor_height;
  ground_options.radius = options.ground_radius;
  ground_options.cell = options.ground_cell;
  ground_options.smoothing = options.ground_smoothing;
  return ground_options;
}

World layout_world(const io::Poses& T_world_lidar, const WorldOptions& options, std::uint64_t seed) {
  const std::vector<PathSample> path = sample_path(T_world_lidar, kStep, options.extension);
  const GroundPassOptions ground_options = ground_pass_options(options);
  // The extensions every 2 m of path, as the ground is 2 m cells.
  const std::vector<double> along = distance_along(T_world_lidar);
  GroundPasses passes = ground_passes(
      ground_track(T_world_lidar, along, path, options.sensor_height, 2, ground_options.max_grade), along,
      ground_options);
  World world;
  world.grounds = std::move(passes.grounds);
  world.ground_begin_along = std::move(passes.begin_along);
  world.ground_of_pose = std::move(passes.pass_of_pose);
  Placer placer(world, path, options);
  Site site{placer, world, options};
  // Big things first, so that they get their places; each walk has its own random stream.
  std::uint64_t stream = 0;
  for (double side : {1.0, -1.0})
    walk_side(path, side, Rng::stream(seed, ++stream), building_spacing, propose_building, site);
  for (double side : {1.0, -1.0}) {
    walk_side(path, side, Rng::stream(seed, ++stream), car_spacing, propose_car, site);
    walk_side(path, side, Rng::stream(seed, ++stream), pole_spacing, propose_pole, site);
    walk_side(path, side, Rng::stream(seed, ++stream), tree_spacing, propose_tree, site);
  }
  return world;
}

}  // namespace topomap::simulate
