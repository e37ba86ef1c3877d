// .pcd and .ply: the header is parsed and checked first (io/cloud_header.hpp), then the body is read from
// that header by io/cloud_ascii.cpp or io/cloud_binary.cpp. PCL's readers are not used: they read a
// word or a short ascii line as 0, convert only float32 fields into PointXYZ (a `property double x` read
// as zeros), allocate what a header claims, and crash on some fuzzed headers.
#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/cloud_ascii.hpp"
#include "io/cloud_binary.hpp"
#include "io/cloud_file.hpp"
#include "io/cloud_header.hpp"
#include "io/error.hpp"

namespace topomap::io {

namespace {

PointCloud read_pcd_or_ply(const std::string& path, bool is_ply) {
  require_regular_file(path, is_ply ? "PLY cloud" : "PCD cloud");
  // Before anything is allocated: every count in the header against the bytes the file holds.
  const detail::CloudHeader header = detail::check_cloud_header(path, is_ply);
  return header.binary ? detail::read_binary_cloud(path, header) : detail::read_ascii_cloud(path, header);
}

}  // namespace

PointCloud read_pcl_file(const std::string& path) {
  return read_pcd_or_ply(path, std::filesystem::path(path).extension() == ".ply");
}

PointCloud read_pcd_file(const std::string& path) {
  return read_pcd_or_ply(path, false);
}

PointCloud read_ply_file(const std::string& path) {
  return read_pcd_or_ply(path, true);
}

}  // namespace topomap::io
