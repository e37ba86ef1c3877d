#include "io/cloud_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/text_parsing.hpp"

namespace topomap::io {

namespace {
constexpr std::size_t kKittiRecordBytes = 16;  // float32 x, y, z, reflectance
/// The largest scan read: 256 MiB, 16.7 million points. A real HDL-64E scan is ~2 MB (~120,000 points) and
/// no spinning lidar gives 100 times that in one revolution; a larger file is not a scan (or a sparse or
/// corrupt one), and reading it whole would take gigabytes.
constexpr std::uint64_t kMaxKittiScanBytes = std::uint64_t{256} << 20;

void append_if_finite(PointCloud& cloud, const Eigen::Vector3d& p, float intensity, bool keep_intensity) {
  if (!p.allFinite()) {
    ++cloud.dropped_nonfinite;
    return;
  }
  cloud.points.push_back(p);
  if (keep_intensity) cloud.intensity.push_back(intensity);
}
}  // namespace

PointCloud read_kitti_bin(const std::string& path) {
  std::ifstream in = detail::open_for_reading(path, true);  // refuses directories, FIFOs, devices
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throw IoError(path, "cannot read the file size: " + ec.message());
  if (size > kMaxKittiScanBytes) {
    throw IoError(path, "file size " + std::to_string(size) + " bytes is more than any lidar scan (at most " +
                            std::to_string(kMaxKittiScanBytes) +
                            " bytes = " + std::to_string(kMaxKittiScanBytes / kKittiRecordBytes) +
                            " points of 16 bytes; a KITTI scan is ~2 MB): not a velodyne scan");
  }
  if (size % kKittiRecordBytes != 0) {
    throw IoError::at_byte(
        path, size - size % kKittiRecordBytes,
        "file size " + std::to_string(size) +
            " is not a multiple of 16 (float32 x, y, z, reflectance): incomplete last point");
  }
  const std::size_t n = size / kKittiRecordBytes;
  std::vector<float> raw(n * 4);
  if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(size))) {
    throw IoError::at_byte(path, static_cast<std::uint64_t>(std::max<std::streamsize>(in.gcount(), 0)),
                           "read failed");
  }
  PointCloud cloud;
  cloud.points.reserve(n);
  cloud.intensity.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float* r = &raw[4 * i];
    append_if_finite(cloud, Eigen::Vector3d(r[0], r[1], r[2]), r[3], true);
  }
  return cloud;
}

void write_kitti_bin(const std::string& path, const PointCloud& cloud) {
  std::vector<float> raw(cloud.points.size() * 4);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f p = cloud.points[i].cast<float>();
    raw[4 * i + 0] = p.x();
    raw[4 * i + 1] = p.y();
    raw[4 * i + 2] = p.z();
    raw[4 * i + 3] = i < cloud.intensity.size() ? cloud.intensity[i] : 0.0f;
  }
  std::ostringstream out;
  out.write(reinterpret_cast<const char*>(raw.data()),
            static_cast<std::streamsize>(raw.size() * sizeof(float)));
  write_file_atomically(path, out.str());
}

PointCloud read_xyz(const std::string& path) {
  PointCloud cloud;
  detail::for_each_number_line(path, [&](std::size_t line, const std::vector<double>& numbers) {
    if (numbers.size() < 3) {
      throw IoError(path, line,
                    "expected at least 3 numbers (x y z), found " + std::to_string(numbers.size()));
    }
    const bool has_intensity =
        numbers.size() >= 4 && (cloud.points.empty() ? true : !cloud.intensity.empty());
    append_if_finite(cloud, Eigen::Vector3d(numbers[0], numbers[1], numbers[2]),
                     has_intensity ? static_cast<float>(numbers[3]) : 0.0f, has_intensity);
  });
  if (cloud.intensity.size() != cloud.points.size()) cloud.intensity.clear();
  return cloud;
}

PointCloud read_cloud(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".bin") return read_kitti_bin(path);
  if (ext == ".xyz" || ext == ".txt") return read_xyz(path);
  if (ext == ".pcd" || ext == ".ply") return read_pcl_file(path);
  throw IoError(path,
                "unknown point cloud extension '" + ext + "' (expected .bin, .xyz, .txt, .pcd or .ply)");
}

}  // namespace topomap::io
