#pragma once
/// \file
/// Internal (not installed): the chi-squared medians and the median that both loop gates
/// (loop_gate.cpp, consistency_gate.cpp) scale their thresholds by.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace topomap::posegraph::detail {

/// Medians of chi-squared variables with 1, 3 and 6 degrees of freedom (a rotation angle; the SE(2)
/// and SE(3) edge errors).
constexpr double kChi2Median1 = 0.4549;
constexpr double kChi2Median3 = 2.366;
constexpr double kChi2Median6 = 5.348;

/// The upper median of `values` (0 when empty); takes a copy because nth_element reorders it.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace topomap::posegraph::detail
