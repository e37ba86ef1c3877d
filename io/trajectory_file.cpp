#include "io/trajectory_file.hpp"

#include <stdexcept>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/text_parsing.hpp"

namespace topomap::io {

std::string tum_trajectory_text(const std::vector<double>& times, const Poses& poses) {
  if (times.size() != poses.size()) {
    throw std::invalid_argument("TUM trajectory: " + std::to_string(poses.size()) + " poses but " +
                                std::to_string(times.size()) + " timestamps");
  }
  std::ostringstream out;
  char buf[256];
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d t = poses[i].translation();
    const Eigen::Quaterniond q(poses[i].rotation());
    std::snprintf(buf, sizeof(buf), "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", times[i], t.x(), t.y(),
                  t.z(), q.x(), q.y(), q.z(), q.w());
    out << buf;
  }
  return out.str();
}

void write_tum_trajectory(const std::string& path, const std::vector<double>& times, const Poses& poses) {
  if (times.size() != poses.size()) {
    throw IoError(path, "cannot write: " + std::to_string(poses.size()) + " poses but " +
                            std::to_string(times.size()) + " timestamps");
  }
  write_file_atomically(path, tum_trajectory_text(times, poses));
}

Poses read_tum_trajectory(const std::string& path, std::vector<double>* times) {
  Poses poses;
  detail::for_each_number_line(path, [&](std::size_t line, const std::vector<double>& v) {
    detail::require_finite_count(path, line, v, 8, "TUM pose (time tx ty tz qx qy qz qw)");
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (q.norm() < 1e-6) throw IoError(path, line, "quaternion has zero length");
    detail::require_plausible_translation(path, line, Eigen::Vector3d(v[1], v[2], v[3]));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    poses.push_back(T);
    if (times) times->push_back(v[0]);
  });
  return poses;
}

}  // namespace topomap::io
