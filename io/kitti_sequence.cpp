#include "io/kitti_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include "io/atomic_file.hpp"
#include "io/cloud_file.hpp"
#include "io/error.hpp"

namespace fs = std::filesystem;

namespace topomap::io {

namespace {

constexpr double kDefaultRateHz = 10.0;  // KITTI's velodyne rate

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// Lists velodyne/NNNNNN.bin sorted by number; other names are ignored. A scan that is not a regular file,
/// a number too large for 64 bits, or two names of one number (1.bin and 000001.bin) is an error.
void list_scans(const std::string& velodyne, std::vector<std::string>& paths,
                std::vector<std::size_t>& numbers) {
  std::vector<std::pair<std::size_t, std::string>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(velodyne, ec)) {
    const fs::path& p = entry.path();
    const std::string stem = p.stem().string();
    if (p.extension() != ".bin" || !all_digits(stem)) continue;
    std::size_t number = 0;
    const auto [end, error] = std::from_chars(stem.data(), stem.data() + stem.size(), number);
    if (error != std::errc() || end != stem.data() + stem.size()) {
      throw IoError(p.string(), "scan number " + stem.substr(0, 40) + " is larger than " +
                                    std::to_string(std::numeric_limits<std::size_t>::max()) +
                                    ": expected NNNNNN.bin, the line of the scan in poses.txt and times.txt");
    }
    require_regular_file(p.string(), "scan");  // a folder or FIFO named 000003.bin
    found.emplace_back(number, p.string());
  }
  if (ec) throw IoError(velodyne, "cannot list the folder: " + ec.message());
  std::sort(found.begin(), found.end());
  for (std::size_t k = 1; k < found.size(); ++k) {
    if (found[k].first == found[k - 1].first) {
      throw IoError(velodyne, fs::path(found[k - 1].second).filename().string() + " and " +
                                  fs::path(found[k].second).filename().string() + " are both scan " +
                                  std::to_string(found[k].first) + ": which one is meant is not clear");
    }
  }
  for (auto& [number, path] : found) {
    numbers.push_back(number);
    paths.push_back(std::move(path));
  }
}

std::string scan_name(std::size_t number) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06zu.bin", number);
  return name;
}

/// KITTI's numbering: scan NNNNNN.bin is entry NNNNNN (0-based) of poses.txt and times.txt, so a file
/// of per-scan lines has exactly last + 1 of them, and scan i's entry is number i, gaps or not.
template <typename T>
std::vector<T> by_scan_number(const std::string& file, std::vector<T> entries,
                              const std::vector<std::size_t>& numbers, const char* what) {
  const std::size_t last = numbers.back();
  if (entries.size() <= last) {
    throw IoError(file, "has " + std::to_string(entries.size()) + " " + what + " but velodyne/ has scan " +
                            scan_name(last) + ", which is entry " + std::to_string(last + 1) +
                            " (scan NNNNNN.bin is entry NNNNNN + 1): fewer " + what + " than scans");
  }
  if (entries.size() > last + 1) {
    throw IoError(file, "has " + std::to_string(entries.size()) + " " + what +
                            " but the last scan in velodyne/ is " + scan_name(last) + ", entry " +
                            std::to_string(last + 1) + ": more " + what + " than scans");
  }
  std::vector<T> out;
  out.reserve(numbers.size());
  for (std::size_t n : numbers) out.push_back(std::move(entries[n]));
  return out;
}

/// True when something has this name, even a dangling link or a folder: the reader then says what it is,
/// rather than the sequence going on as if the file were not there.
bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

/// The first scan number missing before the last one, if any.
std::optional<std::size_t> first_gap(const std::vector<std::size_t>& numbers) {
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    if (numbers[k] != k) return k == 0 ? 0 : numbers[k - 1] + 1;
  }
  return std::nullopt;
}

}  // namespace

KittiSequence::KittiSequence(const std::string& directory, const SequenceOptions& options)
    : directory_(directory) {
  if (!fs::is_directory(directory)) throw IoError(directory, "sequence folder does not exist");
  const std::string velodyne = (fs::path(directory) / "velodyne").string();
  if (!fs::is_directory(velodyne))
    throw IoError(velodyne, "missing: a KITTI sequence keeps its scans in velodyne/");
  list_scans(velodyne, scan_paths_, scan_numbers_);
  if (scan_paths_.empty()) throw IoError(velodyne, "no NNNNNN.bin scans found");
  if (const auto gap = first_gap(scan_numbers_)) {
    notes_.push_back("velodyne/ in " + directory + " has no " + scan_name(*gap) +
                     ": scans are paired with poses and times by their number, not their position");
  }

  const std::string calib_path = (fs::path(directory) / "calib.txt").string();
  if (present(calib_path)) calib_ = read_kitti_calib(calib_path);

  if (options.without_poses && !options.poses_path.empty())
    throw std::invalid_argument("a sequence opened without poses cannot also be given a poses file");
  std::string poses_path = options.poses_path;
  if (poses_path.empty() && !options.without_poses && present(fs::path(directory) / "poses.txt")) {
    poses_path = (fs::path(directory) / "poses.txt").string();
  }
  if (!poses_path.empty()) {
    Poses poses = by_scan_number(poses_path, read_kitti_poses(poses_path), scan_numbers_, "poses");
    if (options.poses_in_lidar_frame) {
      T_world_lidar_ = std::move(poses);
    } else if (calib_) {
      T_world_lidar_ = camera_to_lidar_poses(poses, calib_->T_cam0_velo);
    } else {
      notes_.push_back("no calib.txt in " + directory + ": poses are taken as lidar poses");
      T_world_lidar_ = std::move(poses);
    }
  }

  const std::string times_path = (fs::path(directory) / "times.txt").string();
  if (present(times_path)) {
    times_ = by_scan_number(times_path, read_kitti_times(times_path), scan_numbers_, "timestamps");
  } else {
    notes_.push_back("no times.txt in " + directory + ": 10 Hz assumed");
    for (std::size_t n : scan_numbers_) times_.push_back(static_cast<double>(n) / kDefaultRateHz);
  }
}

Frame KittiSequence::read(std::size_t i) const {
  if (i >= scan_paths_.size()) {
    throw IoError(directory_, "frame " + std::to_string(i) + " requested, the sequence has " +
                                  std::to_string(scan_paths_.size()));
  }
  Frame frame;
  frame.index = scan_numbers_[i];
  frame.time = times_[i];
  if (!T_world_lidar_.empty()) frame.T_world_lidar = T_world_lidar_[i];
  frame.cloud = read_kitti_bin(scan_paths_[i]);
  return frame;
}

std::string scan_path(const std::string& directory, std::size_t index) {
  return (fs::path(directory) / "velodyne" / scan_name(index)).string();
}

}  // namespace topomap::io
