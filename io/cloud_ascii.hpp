#pragma once
/// \file
/// Internal to io/: the ascii body of a PCD or PLY, read by topomap rather than PCL. PCL's ascii readers
/// turn a word, a short line or an out-of-range integer into 0 (or wrap it) without a word, and a point
/// made of such zeros is a point the map would be "free" of; here every value is checked against its
/// declared type, and every record against the header's properties.

#include <string>

#include "io/cloud_header.hpp"
#include "io/point_cloud.hpp"

namespace topomap::io::detail {

/// Reads the records of `header` (checked by check_cloud_header) up to and including the points element
/// (PLY `vertex`, PCD `point`); later PLY elements (faces, edges) are not read. Blank lines are skipped.
/// Throws IoError(path, line, ...) naming the element, the record and the property for a value that is not
/// a number of its type (or out of its range), a record with too few or too many values, or a file that
/// ends early; for a PCD, also for data lines past POINTS. Non-finite points are dropped and counted.
PointCloud read_ascii_cloud(const std::string& path, const CloudHeader& header);

}  // namespace topomap::io::detail
