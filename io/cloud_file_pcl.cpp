// .pcd and .ply: the header is checked here first (io/cloud_header.hpp); an ascii body is read by
// io/cloud_ascii.cpp, a binary one by PCL into its blob, whose fields are then converted by their own types
// (io/cloud_file_pcl_fields.hpp).
// PCL's I/O headers are heavy: they are included in these files only.
#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <filesystem>
#include <new>

#include "io/atomic_file.hpp"
#include "io/cloud_ascii.hpp"
#include "io/cloud_file.hpp"
#include "io/cloud_file_pcl_fields.hpp"
#include "io/cloud_header.hpp"
#include "io/error.hpp"

namespace topomap::io {

namespace {

PointCloud read_with_pcl(const std::string& path, bool is_ply) {
  require_regular_file(path, is_ply ? "PLY cloud" : "PCD cloud");
  // Before PCL allocates anything: every count in the header against the bytes the file holds.
  const detail::CloudHeader header = detail::check_cloud_header(path, is_ply);
  if (!header.binary) return detail::read_ascii_cloud(path, header);
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // its messages would repeat ours, less clearly
  pcl::PCLPointCloud2 blob;
  int status = -1;
  try {
    status = is_ply ? pcl::io::loadPLYFile(path, blob) : pcl::io::loadPCDFile(path, blob);
  } catch (const std::bad_alloc&) {
    throw IoError(path, "out of memory while reading " + std::to_string(header.points) + " points");
  } catch (const std::exception& e) {
    throw IoError(path, "malformed binary data after the header (byte " +
                            std::to_string(header.header_bytes) +
                            " on): the records do not match the header (" + e.what() + ")");
  }
  if (status < 0) {
    throw IoError(path, "malformed binary data after the header (byte " +
                            std::to_string(header.header_bytes) +
                            " on): a list is longer than the file, or a compressed block does not unpack");
  }
  const std::uint64_t parsed = static_cast<std::uint64_t>(blob.width) * blob.height;
  if (parsed != header.points) {
    throw IoError(path, "the header claims " + std::to_string(header.points) + " points, the data holds " +
                            std::to_string(parsed));
  }
  PointCloud cloud;
  detail::append_blob_points(blob, path, cloud);
  return cloud;
}

}  // namespace

PointCloud read_pcl_file(const std::string& path) {
  return read_with_pcl(path, std::filesystem::path(path).extension() == ".ply");
}

PointCloud read_pcd_file(const std::string& path) {
  return read_with_pcl(path, false);
}

PointCloud read_ply_file(const std::string& path) {
  return read_with_pcl(path, true);
}

}  // namespace topomap::io
