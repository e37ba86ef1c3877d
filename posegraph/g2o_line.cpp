#include "posegraph/g2o_line.hpp"

#include <charconv>
#include <cmath>

#include "posegraph/se2.hpp"

namespace topomap::posegraph {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

}  // namespace

G2oLine::G2oLine(const std::string& text, const std::string& file, std::size_t number)
    : text_(text), file_(file), number_(number) {
  const std::string_view view(text_);
  std::size_t start = 0;
  while (start < view.size()) {
    while (start < view.size() && is_space(view[start])) ++start;
    std::size_t end = start;
    while (end < view.size() && !is_space(view[end])) ++end;
    if (end > start) fields_.push_back(view.substr(start, end - start));
    start = end;
  }
  if (!fields_.empty() && fields_.front().front() == '#') fields_.clear();
  if (!fields_.empty()) tag_ = std::string(fields_.front());
}

void G2oLine::expect_values(std::size_t count) const {
  if (fields_.size() != count + 1) {
    throw error(tag_ + " needs " + std::to_string(count) + " values, found " +
                std::to_string(fields_.size() - 1));
  }
}

NodeId G2oLine::id(std::size_t k) const {
  const std::string_view field = fields_.at(k);
  NodeId id = 0;
  const auto [end, status] = std::from_chars(field.data(), field.data() + field.size(), id);
  if (status != std::errc() || end != field.data() + field.size()) {
    throw error("field " + std::to_string(k + 1) + " '" + std::string(field) + "' is not a vertex id");
  }
  return id;
}

double G2oLine::value(std::size_t k) const {
  const std::string_view field = fields_.at(k);
  double value = 0.0;
  const auto [end, status] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (status != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) {
    throw error("field " + std::to_string(k + 1) + " '" + std::string(field) + "' is not a finite number");
  }
  return value;
}

Eigen::Isometry3d G2oLine::se3_pose(std::size_t k) const {
  Eigen::Quaterniond q(value(k + 6), value(k + 3), value(k + 4), value(k + 5));
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-2) {
    throw error("quaternion has norm " + std::to_string(norm) + ", not 1 (expected qx qy qz qw)");
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(value(k), value(k + 1), value(k + 2));
  return pose;
}

Eigen::Isometry3d G2oLine::se2_pose(std::size_t k) const {
  return planar_pose(value(k), value(k + 1), value(k + 2));
}

}  // namespace topomap::posegraph
