#pragma once
/// \file
/// Internal to posegraph/: one line of a g2o file split into fields, with typed access that throws
/// G2oError naming the file, the line and the field on any malformed value.

#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "posegraph/g2o_error.hpp"
#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

class G2oLine {
 public:
  /// Splits `text` at whitespace; a line that is blank or starts with '#' is empty().
  G2oLine(const std::string& text, const std::string& file, std::size_t number);
  // The fields are views into this object's copy of the text.
  G2oLine(const G2oLine&) = delete;
  G2oLine& operator=(const G2oLine&) = delete;

  bool empty() const { return fields_.empty(); }
  std::size_t size() const { return fields_.size(); }  ///< fields, the tag included
  std::size_t number() const { return number_; }
  const std::string& tag() const { return tag_; }

  /// Throws unless exactly `count` fields follow the tag.
  void expect_values(std::size_t count) const;
  /// Field k (0 is the tag) as a vertex id (an integer).
  NodeId id(std::size_t k) const;
  /// Field k as a finite number of magnitude at most `limit` (the unit and what it is for are in
  /// g2o_line.cpp's limits, named in the message).
  double value(std::size_t k, double limit, const char* what) const;
  /// Field k as an information-matrix entry (|value| <= 1e18: a standard deviation of a nanometre).
  double information_entry(std::size_t k) const;
  /// Fields k.. k+6: x y z qx qy qz qw; the quaternion is normalised, one far from unit is an error.
  Eigen::Isometry3d se3_pose(std::size_t k) const;
  /// Fields k.. k+2: x y theta (metres, radians).
  Eigen::Isometry3d se2_pose(std::size_t k) const;
  /// Fields from k: the upper triangle of a symmetric N x N matrix, row by row.
  template <int N>
  Eigen::Matrix<double, N, N> upper_triangle(std::size_t k) const {
    Eigen::Matrix<double, N, N> m;
    for (int r = 0; r < N; ++r) {
      for (int c = r; c < N; ++c) m(r, c) = m(c, r) = information_entry(k++);
    }
    return m;
  }

  G2oError error(const std::string& message) const { return G2oError(file_, number_, message); }

 private:
  std::vector<std::string_view> fields_;
  std::string text_;
  std::string tag_;
  std::string file_;
  std::size_t number_;
};

}  // namespace topomap::posegraph
