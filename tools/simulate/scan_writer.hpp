#pragma once
/// \file
/// Casts and writes the scans of a sequence on several threads, with results independent of the threads.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "io/kitti_files.hpp"
#include "io/point_cloud.hpp"
#include "tools/simulate/bvh.hpp"
#include "tools/simulate/lidar.hpp"

namespace topomap::simulate {

/// Totals of a `ScanWriter::write_all` run.
struct ScanTotals {
  std::size_t points = 0;
  unsigned threads = 0;
};

/// Scans of one world and sensor. Frame i's range noise comes from its own random stream (seed, i), so a
/// scan is the same whichever thread casts it and in whichever order. Frame i is cast through
/// `meshes[mesh_of_frame[i]]` (the world as its pass sees it: obstacles and that pass's ground).
class ScanWriter {
 public:
  ScanWriter(std::vector<const Bvh*> meshes, std::vector<std::uint32_t> mesh_of_frame, LidarModel lidar,
             std::uint64_t seed, std::string out_dir);

  /// The scan of frame `frame` taken at T_world_lidar, points in the lidar frame.
  io::PointCloud scan(std::size_t frame, const Eigen::Isometry3d& T_world_lidar) const;

  /// Casts every pose's scan and writes it to velodyne/NNNNNN.bin, on `threads` threads (0: one per
  /// hardware thread). `progress(done, total)` is called from the calling thread about twice a second
  /// and once at the end. Rethrows the first error of any thread.
  ScanTotals write_all(const io::Poses& T_world_lidar, unsigned threads,
                       const std::function<void(std::size_t, std::size_t)>& progress) const;

 private:
  std::vector<const Bvh*> meshes_;
  std::vector<std::uint32_t> mesh_of_frame_;
  LidarModel lidar_;
  std::vector<Eigen::Vector3d> directions_lidar_;
  std::uint64_t seed_;
  std::string out_dir_;
};

/// Deletes `DIR/velodyne/NNNNNN.bin` files numbered `count` or more, left by an earlier, longer run,
/// so that the folder stays a consistent sequence.
void remove_scans_from(const std::string& dir, std::size_t count);

}  // namespace topomap::simulate
