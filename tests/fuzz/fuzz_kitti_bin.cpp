// libFuzzer target: io::read_kitti_bin (KITTI velodyne scans). The reader takes a path, so every input is
// written to one scratch file first. io::IoError is the reader's documented answer to a bad scan; anything
// else (another exception, a sanitizer report, a broken invariant) is a finding.
#include <cstddef>
#include <cstdint>

#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "tests/fuzz/check.hpp"
#include "tests/fuzz/input_file.hpp"

namespace {

using topomap::fuzz::require;

/// What a successful read promises: every record accounted for, finite points, one intensity each.
void check_cloud(const topomap::io::PointCloud& cloud, std::size_t bytes) {
  require(bytes % 16 == 0);
  require(cloud.points.size() + cloud.dropped_nonfinite == bytes / 16);
  require(cloud.intensity.size() == cloud.points.size());
  for (const Eigen::Vector3d& p : cloud.points) topomap::fuzz::require_finite(p);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static topomap::fuzz::InputFile file("fuzz_kitti_bin");
  const std::string& path = file.write(data, size);
  try {
    check_cloud(topomap::io::read_kitti_bin(path), size);
  } catch (const topomap::io::IoError&) {
    // A malformed scan, reported as documented.
  }
  return 0;
}
