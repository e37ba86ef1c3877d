#include "io/kitti_files.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/text_parsing.hpp"

namespace topomap::io {

namespace {

Eigen::Matrix<double, 3, 4> to_3x4(const std::vector<double>& v, std::size_t first) {
  Eigen::Matrix<double, 3, 4> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[first + static_cast<std::size_t>(4 * r + c)];
  return m;
}

/// KITTI prints 6 significant digits: its rotations are orthonormal to ~1e-6.
constexpr double kMaxOrthogonalityError = 1e-4;

/// A 3x4 [R | t] as an isometry; R is re-orthonormalised only if it is within 1e-4 of a rotation,
/// which KITTI's printed 6-digit matrices are, and rejected otherwise (a reflection too: det R = -1).
Eigen::Isometry3d to_isometry(const Eigen::Matrix<double, 3, 4>& m, const std::string& path,
                              std::size_t line) {
  const Eigen::Matrix3d R = m.leftCols<3>();
  const double orthogonality_error = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  const double det = R.determinant();
  if (orthogonality_error > kMaxOrthogonalityError || det < 0.0) {
    throw IoError(path, line,
                  "the 3x3 block is not a rotation: |R^T R - I| = " + std::to_string(orthogonality_error) +
                      " (at most " + std::to_string(kMaxOrthogonalityError) +
                      "), det R = " + std::to_string(det) + " (expected +1" +
                      (det < 0.0 ? "; a negative one is a reflection)" : ")"));
  }
  detail::require_plausible_translation(path, line, m.col(3));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  T.translation() = m.col(3);
  return T;
}

std::string format_3x4(const Eigen::Matrix<double, 3, 4>& m) {
  std::string s;
  char buf[32];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof(buf), "%.12e", m(r, c));
      if (!s.empty()) s += ' ';
      s += buf;
    }
  }
  return s;
}

}  // namespace

Poses read_kitti_poses(const std::string& path) {
  Poses poses;
  detail::for_each_number_line(path, [&](std::size_t line, const std::vector<double>& numbers) {
    detail::require_finite_count(path, line, numbers, 12, "pose (3x4 row-major)");
    poses.push_back(to_isometry(to_3x4(numbers, 0), path, line));
  });
  return poses;
}

std::string kitti_poses_text(const Poses& poses) {
  std::ostringstream out;
  for (const auto& T : poses) out << format_3x4(T.matrix().topRows<3>()) << '\n';
  return out.str();
}

void write_kitti_poses(const std::string& path, const Poses& poses) {
  write_file_atomically(path, kitti_poses_text(poses));
}

Calibration read_kitti_calib(const std::string& path) {
  Calibration calib;
  for (auto& P : calib.P) P.setZero();
  bool has_tr = false;
  std::map<std::string, std::size_t> line_of;  // key -> the line that set it
  std::vector<double> numbers;
  detail::for_each_content_line(path, [&](std::size_t line, std::string_view text) {
    const auto colon = text.find(':');
    if (colon == std::string::npos) throw IoError(path, line, "expected 'KEY: 12 numbers'");
    const std::string key(text.substr(0, colon));
    // Tr_velo_to_cam is Tr's name in KITTI's raw data: the same matrix.
    const std::string same = key == "Tr_velo_to_cam" ? "Tr" : key;
    const auto [first, fresh] = line_of.emplace(same, line);
    if (!fresh) {
      throw IoError(path, line,
                    "a second '" + key + ":' line (the first is line " + std::to_string(first->second) +
                        "): which one is meant is not clear");
    }
    detail::parse_numbers_or_throw(path, line, text.substr(colon + 1), numbers);
    if (key == "Tr" || key == "Tr_velo_to_cam") {
      detail::require_finite_count(path, line, numbers, 12, key);
      calib.T_cam0_velo = to_isometry(to_3x4(numbers, 0), path, line);
      has_tr = true;
    } else if (key.size() == 2 && key[0] == 'P' && key[1] >= '0' && key[1] <= '3') {
      detail::require_finite_count(path, line, numbers, 12, key);
      calib.P[key[1] - '0'] = to_3x4(numbers, 0);
    }
  });
  if (!has_tr) throw IoError(path, "no 'Tr:' line (velodyne to cam0 transform)");
  return calib;
}

void write_kitti_calib(const std::string& path, const Calibration& calib) {
  std::ostringstream out;
  for (int i = 0; i < 4; ++i) out << 'P' << i << ": " << format_3x4(calib.P[i]) << '\n';
  out << "Tr: " << format_3x4(calib.T_cam0_velo.matrix().topRows<3>()) << '\n';
  write_file_atomically(path, out.str());
}

std::vector<double> read_kitti_times(const std::string& path) {
  std::vector<double> times;
  detail::for_each_number_line(path, [&](std::size_t line, const std::vector<double>& numbers) {
    detail::require_finite_count(path, line, numbers, 1, "timestamp");
    if (!times.empty() && numbers[0] < times.back()) {
      throw IoError(path, line,
                    "timestamp decreases (" + std::to_string(numbers[0]) + " after " +
                        std::to_string(times.back()) + ")");
    }
    times.push_back(numbers[0]);
  });
  return times;
}

void write_kitti_times(const std::string& path, const std::vector<double>& times) {
  std::ostringstream out;
  char buf[32];
  for (double t : times) {
    std::snprintf(buf, sizeof(buf), "%.6e", t);
    out << buf << '\n';
  }
  write_file_atomically(path, out.str());
}

Poses camera_to_lidar_poses(const Poses& T_cam0_cami, const Eigen::Isometry3d& T_cam0_velo) {
  Poses out;
  out.reserve(T_cam0_cami.size());
  const Eigen::Isometry3d T_velo_cam0 = T_cam0_velo.inverse();
  for (const auto& T : T_cam0_cami) out.push_back(T_velo_cam0 * T * T_cam0_velo);
  return out;
}

Poses lidar_to_camera_poses(const Poses& T_world_lidar, const Eigen::Isometry3d& T_cam0_velo) {
  Poses out;
  out.reserve(T_world_lidar.size());
  const Eigen::Isometry3d T_velo_cam0 = T_cam0_velo.inverse();
  for (const auto& T : T_world_lidar) out.push_back(T_cam0_velo * T * T_velo_cam0);
  return out;
}

}  // namespace topomap::io
