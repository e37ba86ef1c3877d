#pragma once
/// \file
/// Internal to io/: PCL's cloud blob to topomap points, converting each field by its own type.
/// pcl::fromPCLPointCloud2 into PointXYZ copies only float32 fields and leaves the others at zero, so a
/// `property double x` or a PCD `SIZE 8` cloud read as zeros; this converter reads every numeric type.

#include <pcl/PCLPointCloud2.h>

#include <string>

#include "io/point_cloud.hpp"

namespace topomap::io::detail {

/// Appends the blob's points (x, y, z as double; intensity as float when the blob has it). Points with a
/// non-finite coordinate are dropped and counted. Throws IoError naming `path` when a field is missing,
/// not a number type, or lies outside the record, or when the blob holds fewer bytes than its size says.
void append_blob_points(const pcl::PCLPointCloud2& blob, const std::string& path, PointCloud& cloud);

}  // namespace topomap::io::detail
