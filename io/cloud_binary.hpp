#pragma once
/// \file
/// Internal to io/: the binary body of a PCD (binary, binary_compressed) or PLY (both byte orders), read by
/// topomap from the header it checked. PCL's own readers parse the header again their own way and crash on
/// some that pass any check (a fuzzed PCD made PCDReader::read read address 0), so PCL is used only to
/// unpack LZF.

#include <string>

#include "io/cloud_header.hpp"
#include "io/point_cloud.hpp"

namespace topomap::io::detail {

/// Reads the records of `header` (checked by check_cloud_header) up to and including the points element.
/// Every value is converted by its declared type into double. Throws IoError naming the byte offset for a
/// list that runs past the end of the file, or a compressed block that does not unpack to the size the
/// header gives. Non-finite points are dropped and counted.
PointCloud read_binary_cloud(const std::string& path, const CloudHeader& header);

}  // namespace topomap::io::detail
