#pragma once
/// \file
/// The ground as one heightfield per pass of the trajectory. A real trajectory (KITTI's ground truth) can
/// come back to a place it drove before at another height (2-6 m lower on KITTI 08 frames 1640-1840 than
/// on frames 77-238 beside them), so no single heightfield lies the mounting height below both passes.
/// The path is therefore cut into passes wherever it comes back near its own pass at another height; each
/// pass has its own ground, and each frame's scan sees the ground of its pass (and every obstacle).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "io/kitti_files.hpp"
#include "tools/simulate/ground.hpp"
#include "tools/simulate/path_samples.hpp"
#include "tools/simulate/xy_grid.hpp"

namespace topomap::simulate {

/// How passes are told apart and how each pass's ground is made; lengths in metres.
struct GroundPassOptions {
  double sensor_height = 1.73;  ///< ground points lie this far below the sensor along its z axis
  double radius = 110.0;        ///< a pass's ground covers this distance around its own path
  double cell = 2.0;            ///< heightfield cell edge
  double smoothing = 2.0;       ///< std. deviation of the height smoothing at the path (grows away)
  /// Two ground points conflict (cannot lie on one heightfield within the tolerance) when they are within
  /// `conflict_radius` of each other in x-y and their heights differ by more than `conflict_height` plus,
  /// for points less than `conflict_separation` apart along the path (the same stretch of road), the rise
  /// a grade of `max_grade` makes over their x-y distance. The radius covers the smoothing's reach
  /// (3 sigma = 6 m) with a margin; the height is half the 0.3 m tolerance of the mounting height; the
  /// separation exceeds the road length within the radius; roads are rarely steeper than the grade, while
  /// KITTI 08's ground truth climbs 4.7 m over 1.4 m (frames 25-50), which is a new pass at every frame.
  double conflict_radius = 8.0;
  double conflict_height = 0.15;
  double conflict_separation = 60.0;
  double max_grade = 0.12;
};

/// Whether ground points a and b (world frame; a driven first, `along` metres before b) cannot lie on
/// one heightfield: within conflict_radius of each other in x-y, b is farther than conflict_height from
/// a's road continued to b (a revisit: a's road slope times their x-y offset) or, on the same stretch of
/// road (along <= conflict_separation), the two differ by more than conflict_height plus the rise of
/// max_grade over their x-y distance. `slope_a`: a's road slope (road_slopes).
bool heights_conflict(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double along,
                      const Eigen::Vector2d& slope_a, const GroundPassOptions& options);

/// Per point of a path (`along`: increasing distances along it, metres), the road's rise per metre of x-y
/// displacement: its grade over +-5 m of path (at most max_grade steep) times its x-y heading. Zero where
/// the path moves less than 5 m in x-y within that stretch (standing).
std::vector<Eigen::Vector2d> road_slopes(const std::vector<Eigen::Vector3d>& points,
                                         const std::vector<double>& along, double max_grade);

/// Ground points under the sensor (its position minus sensor_height straight down; the extensions': along
/// the sensor's z axis, as the path samples have it) with their distances
/// along the path: one per pose (a pose within 2 m in x-y and 0.05 m in height of the last one kept is
/// left out), so that every pose's own ground point is in its pass, and the path's extensions beyond the
/// first and last pose (`path` samples with `along` outside the poses' range, every `stride`-th).
struct GroundTrack {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> along;
  std::vector<Eigen::Vector2d> slope;  ///< road_slopes of the points
};
GroundTrack ground_track(const io::Poses& T_world_lidar, const std::vector<double>& along_of_pose,
                         const std::vector<PathSample>& path, double sensor_height, std::size_t stride,
                         double max_grade);

/// Index (into track.points) of the first point of every pass: 0, then each point that conflicts with an
/// earlier point of the pass it would continue.
std::vector<std::size_t> pass_starts(const GroundTrack& track, const GroundPassOptions& options);

/// The grounds of the passes and the pass of every pose.
struct GroundPasses {
  std::vector<GroundHeightfield> grounds;  ///< one per pass, in the order driven
  std::vector<double> begin_along;         ///< distance along the path where each pass begins, metres
  std::vector<std::uint32_t> pass_of_pose;
};

/// Pass p's ground: present within `radius` of p's own points, heights from p's own points and every other
/// point that conflicts with none of them (so that away from p's road the ground follows the other roads).
/// `along_of_pose` gives each pose's distance along the path (trajectory.hpp distance_along).
GroundPasses ground_passes(const GroundTrack& track, const std::vector<double>& along_of_pose,
                           const GroundPassOptions& options);

/// Lowest of the grounds present at world (x, y), or nothing where none is.
std::optional<double> lowest_ground_at(const std::vector<GroundHeightfield>& grounds, double x, double y);

}  // namespace topomap::simulate
