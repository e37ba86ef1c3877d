#include "io/kitti_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "io/cloud_file.hpp"
#include "io/error.hpp"

namespace fs = std::filesystem;

namespace topomap::io {

namespace {

constexpr double kDefaultRateHz = 10.0;  // KITTI's velodyne rate

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// Lists velodyne/NNNNNN.bin sorted by number; other files are ignored.
void list_scans(const std::string& velodyne, std::vector<std::string>& paths,
                std::vector<std::size_t>& numbers) {
  std::vector<std::pair<std::size_t, std::string>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(velodyne, ec)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".bin" || !all_digits(p.stem().string())) continue;
    found.emplace_back(std::stoull(p.stem().string()), p.string());
  }
  if (ec) throw IoError(velodyne, "cannot list the folder: " + ec.message());
  std::sort(found.begin(), found.end());
  for (auto& [number, path] : found) {
    numbers.push_back(number);
    paths.push_back(std::move(path));
  }
}

void require_count(const std::string& file, std::size_t count, std::size_t scans, const char* what) {
  if (count == scans) return;
  throw IoError(file, "has " + std::to_string(count) + " " + what + " but velodyne/ has " +
                          std::to_string(scans) + " scans: " + (count > scans ? "more " : "fewer ") + what +
                          " than scans");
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

  const std::string calib_path = (fs::path(directory) / "calib.txt").string();
  if (fs::exists(calib_path)) calib_ = read_kitti_calib(calib_path);

  std::string poses_path = options.poses_path;
  if (poses_path.empty() && fs::exists(fs::path(directory) / "poses.txt")) {
    poses_path = (fs::path(directory) / "poses.txt").string();
  }
  if (!poses_path.empty()) {
    Poses poses = read_kitti_poses(poses_path);
    require_count(poses_path, poses.size(), scan_paths_.size(), "poses");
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
  if (fs::exists(times_path)) {
    times_ = read_kitti_times(times_path);
    require_count(times_path, times_.size(), scan_paths_.size(), "timestamps");
  } else {
    notes_.push_back("no times.txt in " + directory + ": 10 Hz assumed");
    for (std::size_t i = 0; i < scan_paths_.size(); ++i)
      times_.push_back(static_cast<double>(i) / kDefaultRateHz);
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
  char name[32];
  std::snprintf(name, sizeof(name), "%06zu.bin", index);
  return (fs::path(directory) / "velodyne" / name).string();
}

}  // namespace topomap::io
