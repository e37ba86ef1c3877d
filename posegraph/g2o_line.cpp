#include "posegraph/g2o_line.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "posegraph/se2.hpp"

namespace topomap::posegraph {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// Limits on a g2o line's numbers, far beyond any real graph and well inside double's range: a value
/// past them is a corrupt file, and would lose all precision or overflow in the solver (cos(1e30) says
/// nothing of an angle, and chi2 squares the errors).
constexpr double kMaxCoordinate = 1e9;    ///< metres: positions and translations (6.5 times the Sun)
constexpr double kMaxAngle = 1e4;         ///< radians: SE(2) headings (about 1600 turns)
constexpr double kMaxQuaternion = 10.0;   ///< a quaternion component (the norm is checked as well)
constexpr double kMaxInformation = 1e18;  ///< an information entry (sigma of 1e-9 m or rad)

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

double G2oLine::value(std::size_t k, double limit, const char* what) const {
  const std::string_view field = fields_.at(k);
  double value = 0.0;
  const auto [end, status] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (status != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) {
    throw error("field " + std::to_string(k + 1) + " '" + std::string(field) + "' is not a finite number");
  }
  if (std::abs(value) > limit) {
    std::ostringstream bound;
    bound << limit;
    throw error("field " + std::to_string(k + 1) + " '" + std::string(field) + "': " + what +
                " out of range (magnitude at most " + bound.str() + ")");
  }
  return value;
}

double G2oLine::information_entry(std::size_t k) const {
  return value(k, kMaxInformation, "information entry");
}

Eigen::Isometry3d G2oLine::se3_pose(std::size_t k) const {
  const auto component = [this](std::size_t i) { return value(i, kMaxQuaternion, "quaternion component"); };
  Eigen::Quaterniond q(component(k + 6), component(k + 3), component(k + 4), component(k + 5));
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-2) {
    throw error("quaternion has norm " + std::to_string(norm) + ", not 1 (expected qx qy qz qw)");
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() =
      Eigen::Vector3d(value(k, kMaxCoordinate, "position (m)"), value(k + 1, kMaxCoordinate, "position (m)"),
                      value(k + 2, kMaxCoordinate, "position (m)"));
  return pose;
}

Eigen::Isometry3d G2oLine::se2_pose(std::size_t k) const {
  return planar_pose(value(k, kMaxCoordinate, "position (m)"), value(k + 1, kMaxCoordinate, "position (m)"),
                     value(k + 2, kMaxAngle, "angle (rad)"));
}

}  // namespace topomap::posegraph
