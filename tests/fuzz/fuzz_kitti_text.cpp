// libFuzzer target: the text files of a KITTI sequence (io::read_kitti_poses, read_kitti_calib,
// read_kitti_times). Every input is given to all three readers, so one corpus grows coverage in each.
// The readers take a path: the input is written to one scratch file first. io::IoError is the documented
// answer to a malformed file; anything else is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "io/error.hpp"
#include "io/kitti_files.hpp"
#include "tests/fuzz/check.hpp"
#include "tests/fuzz/input_file.hpp"

namespace {

using topomap::fuzz::require;
using topomap::fuzz::require_finite;

/// A pose the readers hand out is finite and rigid (they re-orthonormalise what they accept).
void check_pose(const Eigen::Isometry3d& T) {
  require_finite(T.matrix());
  require((T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-9);
  require(T.linear().determinant() > 0.0);
}

void check_poses(const topomap::io::Poses& poses) {
  for (const Eigen::Isometry3d& T : poses) check_pose(T);
}

void check_calib(const topomap::io::Calibration& calib) {
  check_pose(calib.T_cam0_velo);
  for (const auto& P : calib.P) require_finite(P);
}

void check_times(const std::vector<double>& times) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    require(std::isfinite(times[i]));
    require(i == 0 || times[i] >= times[i - 1]);
  }
}

/// Runs one reader; its IoError is a normal outcome.
void read(const std::function<void()>& reader) {
  try {
    reader();
  } catch (const topomap::io::IoError&) {
    // A malformed file, reported as documented.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static topomap::fuzz::InputFile file("fuzz_kitti_text");
  const std::string& path = file.write(data, size);
  read([&] { check_poses(topomap::io::read_kitti_poses(path)); });
  read([&] { check_calib(topomap::io::read_kitti_calib(path)); });
  read([&] { check_times(topomap::io::read_kitti_times(path)); });
  return 0;
}
