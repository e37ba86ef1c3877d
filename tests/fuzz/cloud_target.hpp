#pragma once
/// \file
/// The body shared by the PLY and PCD fuzz targets (io::read_ply_file, io::read_pcd_file: the header check
/// of io/cloud_header*.cpp, then the ascii reader of io/cloud_ascii.cpp or the binary one of
/// io/cloud_binary.cpp). The readers take a path, so every input is written to one scratch file first.
/// io::IoError is the readers' documented answer to a malformed file; anything else (another exception, a
/// sanitizer report, an allocation past -rss_limit_mb, a broken invariant) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "tests/fuzz/check.hpp"
#include "tests/fuzz/input_file.hpp"

namespace topomap::fuzz {

/// What a successful read promises: finite points, intensity for all of them or none, and no more points
/// than the file has bytes (a point takes at least one byte of binary data or two of ascii).
inline void check_cloud(const io::PointCloud& cloud, std::size_t bytes) {
  require(cloud.intensity.empty() || cloud.intensity.size() == cloud.points.size());
  require(cloud.points.size() + cloud.dropped_nonfinite <= bytes);
  for (const Eigen::Vector3d& p : cloud.points) require_finite(p);
}

/// Writes the input to `file` and reads it with `reader` (a function of the path).
template <typename Reader>
int fuzz_cloud_reader(InputFile& file, Reader reader, const std::uint8_t* data, std::size_t size) {
  const std::string& path = file.write(data, size);
  try {
    check_cloud(reader(path), size);
  } catch (const io::IoError&) {
    // A malformed cloud, reported as documented.
  }
  return 0;
}

}  // namespace topomap::fuzz
