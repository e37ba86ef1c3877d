#pragma once
/// \file
/// Single point clouds: KITTI `.bin`, `.xyz` text, and `.pcd` / `.ply` through PCL.

#include <string>

#include "io/point_cloud.hpp"

namespace topomap::io {

/// Reads a KITTI velodyne scan: float32 x, y, z, reflectance per point (16 bytes).
/// Throws IoError when the file is missing or its size is not a multiple of 16 (naming the byte offset
/// of the incomplete record). Non-finite points are dropped and counted.
PointCloud read_kitti_bin(const std::string& path);

/// Writes a KITTI velodyne scan (float32; intensity 0 where the cloud has none).
void write_kitti_bin(const std::string& path, const PointCloud& cloud);

/// Reads `x y z [more columns ignored]` per line; '#' starts a comment, blank lines are skipped.
/// A line with fewer than three numbers is an error naming the line.
PointCloud read_xyz(const std::string& path);

/// Reads `.pcd` or `.ply` with PCL (x, y, z fields; intensity when present).
PointCloud read_pcl_file(const std::string& path);

/// Picks the reader from the extension: .bin, .xyz/.txt, .pcd, .ply. Unknown extensions are an error.
PointCloud read_cloud(const std::string& path);

}  // namespace topomap::io
