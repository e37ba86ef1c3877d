#pragma once
/// \file
/// The local map of the ICP odometry: real measured points (world frame, metres) in a hash of voxels,
/// at most a fixed number per voxel, cropped to a radius around the sensor. Nearest-neighbour queries
/// look at the 27 voxels around a point, so nothing is rebuilt when points are added or removed. Each
/// voxel also keeps the normal of its points when they lie on a plane (ICP uses the plane there: on a flat
/// ground, point-to-point pairs between the rings of two scans would pull the motion back to zero).

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <unordered_map>
#include <vector>

#include "mapping/odometry/cell_hash.hpp"

namespace topomap::mapping {

class VoxelHashMap {
 public:
  /// `voxel_size` (m): edge of a voxel; a query finds neighbours up to at least this far.
  /// `max_points_per_voxel`: later points falling in a full voxel are dropped (bounded memory and time).
  VoxelHashMap(double voxel_size, std::size_t max_points_per_voxel);

  /// Adds points (world frame) while their voxel has room; their voxels' shape is taken from them alone.
  void add(const std::vector<Eigen::Vector3d>& points_world);
  /// The same for downsampled points, `represented[i]` being how many measured points `points_world[i]`
  /// stands for (voxel_downsample's count): each voxel counts the measured points of all the points that
  /// fall in it, kept or not, and is called planar only from kMinPlaneMeasurements of them.
  void add(const std::vector<Eigen::Vector3d>& points_world, const std::vector<std::size_t>& represented);
  /// Drops every voxel whose first point lies farther than `radius` metres from `centre`.
  void crop(const Eigen::Vector3d& centre, double radius);

  struct Neighbour {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    double squared_distance = -1.0;  ///< m^2; negative: no map point in the 27 voxels around the query
    Eigen::Vector3i voxel = Eigen::Vector3i::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< of the point's voxel; zero: not planar
    /// m^2: variance of the voxel's points along `normal` (their spread about the plane); 0 when not
    /// planar.
    double normal_variance = 0.0;
    bool shaped = false;  ///< the voxel's points tell its shape (enough of them, not a single line)
  };
  /// Fewer points than this in a voxel do not tell its shape (plane or not).
  static constexpr std::size_t kMinShapePoints = 4;
  /// With the measured points counted (the second add()), a voxel is called planar only when at least
  /// this many of them fell in it. In a cloud of bushes a third of the voxels holding 4 to 9 points look
  /// planar by chance (tests/mapping/test_icp_odometry.cpp); the ground and walls near a sensor are hit
  /// by tens of points a voxel.
  static constexpr std::size_t kMinPlaneMeasurements = 15;
  /// The map point nearest `query` among the 27 voxels around (and including) the query's voxel, if
  /// nearer than sqrt(max_squared_distance) metres. Every map point within one voxel edge of the query
  /// is in those voxels, so up to that distance this is the true nearest point; farther points are found
  /// only when they lie in the 27 voxels (the search is bounded by the voxel, as in KISS-ICP, whatever
  /// the distance asked for).
  Neighbour nearest(const Eigen::Vector3d& query,
                    double max_squared_distance = std::numeric_limits<double>::infinity()) const;
  /// The points of one voxel (empty if absent).
  const std::vector<Eigen::Vector3d>& voxel_points(const Eigen::Vector3i& voxel) const;
  /// The plane normal of one voxel's points (unit), or zero when absent, too few or not flat.
  Eigen::Vector3d voxel_normal(const Eigen::Vector3i& voxel) const;

  Eigen::Vector3i voxel_of(const Eigen::Vector3d& p) const;
  bool empty() const { return voxels_.empty(); }
  std::size_t voxels() const { return voxels_.size(); }
  std::size_t points() const { return points_; }
  std::size_t max_points_per_voxel() const { return max_per_voxel_; }
  double voxel_size() const { return voxel_size_; }
  /// Every point, for inspection and tests (order unspecified).
  std::vector<Eigen::Vector3d> all_points() const;

 private:
  double voxel_size_;
  std::size_t max_per_voxel_;
  std::size_t points_ = 0;
  struct Voxel {
    std::vector<Eigen::Vector3d> points;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double normal_variance = 0.0;
    bool shaped = false;
    /// Measured points that fell in the voxel, saturating at kMinPlaneMeasurements.
    std::size_t measured = 0;
    void update_shape();
  };
  /// Adds the points to their voxels while there is room, and each point's count of measured points
  /// (saturating at kMinPlaneMeasurements; all count as plenty when `represented` is null); returns the
  /// voxels whose shape may have changed.
  std::vector<Voxel*> store(const std::vector<Eigen::Vector3d>& points_world,
                            const std::vector<std::size_t>* represented);
  std::unordered_map<Eigen::Vector3i, Voxel, CellHash> voxels_;
};

}  // namespace topomap::mapping
