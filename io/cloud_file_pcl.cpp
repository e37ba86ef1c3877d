// PCL's I/O headers are heavy: they are included here only.
#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>

#include "io/cloud_file.hpp"
#include "io/error.hpp"

namespace topomap::io {

namespace {
bool has_field(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields) {
    if (f.name == name) return true;
  }
  return false;
}
/// Converts the blob to PCL points of type P and keeps the finite ones (with intensity when P has it).
template <typename P>
void append_points(const pcl::PCLPointCloud2& blob, PointCloud& cloud) {
  pcl::PointCloud<P> points;
  pcl::fromPCLPointCloud2(blob, points);
  for (const auto& p : points) {
    const Eigen::Vector3d q(p.x, p.y, p.z);
    if (!q.allFinite()) {
      ++cloud.dropped_nonfinite;
      continue;
    }
    cloud.points.push_back(q);
    if constexpr (std::is_same_v<P, pcl::PointXYZI>) cloud.intensity.push_back(p.intensity);
  }
}

/// PCL's readers trust their input and can crash on garbage, so the header is checked here first:
/// a PCD needs FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, POINTS and DATA before its data; a PLY needs
/// "ply", a format line, a vertex element and end_header. Throws IoError naming the line.
void check_header(const std::string& path, bool is_ply) {
  std::ifstream in(path);
  std::string line;
  std::set<std::string> keys;
  constexpr std::size_t kMaxHeaderLines = 200;
  for (std::size_t n = 1; n <= kMaxHeaderLines && std::getline(in, line); ++n) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (is_ply && n == 1 && key != "ply") throw IoError(path, 1, "not a PLY file (first line is not 'ply')");
    if (key.empty() || key[0] == '#' || key == "comment") continue;
    keys.insert(key);
    if (is_ply && key == "element") {
      std::string name;
      words >> name;
      keys.insert("element " + name);
    }
    const bool done = is_ply ? key == "end_header" : key == "DATA";
    if (!done) continue;
    const std::vector<std::string> required =
        is_ply ? std::vector<std::string>{"format", "element vertex"}
               : std::vector<std::string>{"FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "POINTS"};
    for (const auto& r : required) {
      if (!keys.count(r)) throw IoError(path, n, "header ends without '" + r + "'");
    }
    return;
  }
  throw IoError(path, std::string("no '") + (is_ply ? "end_header" : "DATA") + "' line within the first " +
                          std::to_string(kMaxHeaderLines) + " lines: not a " + (is_ply ? "PLY" : "PCD") +
                          " file");
}

}  // namespace

PointCloud read_pcl_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw IoError(path, "cannot open for reading (missing or not a file)");
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  const bool is_ply = std::filesystem::path(path).extension() == ".ply";
  check_header(path, is_ply);
  pcl::PCLPointCloud2 blob;
  int status = -1;
  try {
    status = is_ply ? pcl::io::loadPLYFile(path, blob) : pcl::io::loadPCDFile(path, blob);
  } catch (const std::exception& e) {
    throw IoError(path, std::string("PCL could not parse the file: ") + e.what());
  }
  if (status < 0) throw IoError(path, "PCL could not parse the file (see the message above)");
  for (const char* axis : {"x", "y", "z"}) {
    if (!has_field(blob, axis)) throw IoError(path, std::string("no '") + axis + "' field");
  }
  PointCloud cloud;
  if (has_field(blob, "intensity")) {
    append_points<pcl::PointXYZI>(blob, cloud);
  } else {
    append_points<pcl::PointXYZ>(blob, cloud);
  }
  return cloud;
}

}  // namespace topomap::io
