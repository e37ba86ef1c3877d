#pragma once
/// \file
/// Single point clouds: KITTI `.bin`, `.xyz` text, and `.pcd` / `.ply` through PCL.

#include <string>

#include "io/point_cloud.hpp"

namespace topomap::io {

/// Reads a KITTI velodyne scan: float32 x, y, z, reflectance per point (16 bytes).
/// Throws IoError when the file is missing or not a regular file, larger than 256 MiB (16.7 million points,
/// 100 times a real scan: refused before anything is allocated), or its size is not a multiple of 16
/// (naming the byte offset of the incomplete record). Non-finite points are dropped and counted.
PointCloud read_kitti_bin(const std::string& path);

/// Writes a KITTI velodyne scan (float32; intensity 0 where the cloud has none).
void write_kitti_bin(const std::string& path, const PointCloud& cloud);

/// Reads `x y z [more columns ignored]` per line; '#' starts a comment, blank lines are skipped.
/// A line with fewer than three numbers is an error naming the line.
PointCloud read_xyz(const std::string& path);

/// Reads `.pcd` or `.ply` with PCL (x, y, z fields; intensity when present), PLY when the extension is
/// `.ply`. Every numeric type is converted (PLY char..double and int8..float64; PCD TYPE F/I/U with
/// SIZE 1/2/4/8), in ascii and binary (PLY little and big endian, PCD binary and binary_compressed).
/// The header is checked before PCL reads the data: a count the file is too short to hold, a type that is
/// not a number, a missing x/y/z field, or a truncated body is an IoError naming the file and the line or
/// byte. Non-finite points are dropped and counted.
PointCloud read_pcl_file(const std::string& path);
/// read_pcl_file for a PCD or a PLY whatever the extension.
PointCloud read_pcd_file(const std::string& path);
PointCloud read_ply_file(const std::string& path);

/// Picks the reader from the extension: .bin, .xyz/.txt, .pcd, .ply. Unknown extensions are an error.
PointCloud read_cloud(const std::string& path);

}  // namespace topomap::io
