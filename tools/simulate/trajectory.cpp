#include "tools/simulate/trajectory.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace topomap::simulate {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Isometry3d orthonormalized(const Eigen::Isometry3d& T) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(T.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d out = T;
  out.linear() = svd.matrixU() * svd.matrixV().transpose();
  return out;
}

std::filesystem::path executable_directory() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

std::string default_trajectory_path() {
  const std::filesystem::path relative = "data/kitti/poses/00.txt";
  std::vector<std::filesystem::path> candidates = {std::filesystem::path(TOPOMAP_SIMULATE_SHARED_DIR) /
                                                   relative};
  const std::filesystem::path exe_dir = executable_directory();
  // build/bin/topomap and build/tests/test_x both sit two levels below the repository root.
  if (!exe_dir.empty()) candidates.push_back(exe_dir / "../../../shared" / relative);
  for (const auto& candidate : candidates) {
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error)) return candidate.lexically_normal().string();
  }
  return {};
}

io::Poses kitti_trajectory(const std::string& path, const Eigen::Isometry3d& T_cam0_velo, std::size_t first,
                           std::size_t frames) {
  const io::Poses T_cam = io::read_kitti_poses(path);
  if (frames == 0 || first > T_cam.size() || frames > T_cam.size() - first) {  // no size_t wrap-around
    throw std::runtime_error(path + ": has " + std::to_string(T_cam.size()) + " poses, but " +
                             std::to_string(frames) + " frames from frame " + std::to_string(first) +
                             " were asked for (--first, --frames)");
  }
  const io::Poses T_lidar =
      io::camera_to_lidar_poses(io::Poses(T_cam.begin() + static_cast<std::ptrdiff_t>(first),
                                          T_cam.begin() + static_cast<std::ptrdiff_t>(first + frames)),
                                T_cam0_velo);
  const Eigen::Isometry3d T_first_inv = orthonormalized(T_lidar.front()).inverse();
  io::Poses out;
  out.reserve(frames);
  for (const Eigen::Isometry3d& T : T_lidar) out.push_back(orthonormalized(T_first_inv * orthonormalized(T)));
  return out;
}

io::Poses builtin_loop_trajectory(std::size_t frames) {
  const double length_x = 220.0, length_y = 100.0, radius = 20.0, step = 0.8;
  const double straight_x = length_x - 2 * radius, straight_y = length_y - 2 * radius;
  const double arc = 0.5 * kPi * radius;
  const double lap = 2 * straight_x + 2 * straight_y + 4 * arc;
  io::Poses out;
  out.reserve(frames);
  for (std::size_t i = 0; i < frames; ++i) {
    double s = std::fmod(static_cast<double>(i) * step, lap);
    Eigen::Vector2d position(0.0, 0.0);
    double heading = 0.0;
    // Walk the four straight + quarter-circle pieces counter-clockwise.
    for (int side = 0; side < 4; ++side) {
      const double straight = side % 2 == 0 ? straight_x : straight_y;
      const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
      if (s <= straight) {
        position += s * dir;
        break;
      }
      position += straight * dir;
      s -= straight;
      const Eigen::Vector2d centre = position + radius * Eigen::Vector2d(-dir.y(), dir.x());
      const double turn = std::min(s, arc) / radius;
      position = centre + radius * Eigen::Vector2d(std::sin(heading + turn), -std::cos(heading + turn));
      heading += turn;
      if (s <= arc) break;
      s -= arc;
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(position.x(), position.y(), 0.0);
    out.push_back(T);
  }
  return out;
}

std::vector<double> distance_along(const io::Poses& T_world_lidar) {
  std::vector<double> out(T_world_lidar.size(), 0.0);
  for (std::size_t i = 1; i < T_world_lidar.size(); ++i) {
    out[i] = out[i - 1] + (T_world_lidar[i].translation() - T_world_lidar[i - 1].translation()).norm();
  }
  return out;
}

}  // namespace topomap::simulate
