// libFuzzer target: io::read_ply_file (PLY clouds: the header check of io/cloud_header*.cpp, then the ascii
// reader of io/cloud_ascii.cpp or the binary one of io/cloud_binary.cpp). The reader takes a path, so every
// input is written to one scratch file first. io::IoError is the reader's documented answer to a malformed
// file; anything else (another exception, a sanitizer report, an allocation past -rss_limit_mb, a broken
// invariant) is a finding.
#include <cstddef>
#include <cstdint>

#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "tests/fuzz/check.hpp"
#include "tests/fuzz/input_file.hpp"

namespace {

using topomap::fuzz::require;

/// What a successful read promises: finite points, intensity for all of them or none, and no more points
/// than the file has bytes (a point takes at least one byte of binary data or two of ascii).
void check_cloud(const topomap::io::PointCloud& cloud, std::size_t bytes) {
  require(cloud.intensity.empty() || cloud.intensity.size() == cloud.points.size());
  require(cloud.points.size() + cloud.dropped_nonfinite <= bytes);
  for (const Eigen::Vector3d& p : cloud.points) topomap::fuzz::require_finite(p);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static topomap::fuzz::InputFile file("fuzz_ply");
  const std::string& path = file.write(data, size);
  try {
    check_cloud(topomap::io::read_ply_file(path), size);
  } catch (const topomap::io::IoError&) {
    // A malformed cloud, reported as documented.
  }
  return 0;
}
