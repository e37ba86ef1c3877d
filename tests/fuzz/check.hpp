#pragma once
/// \file
/// Invariant checks in fuzz targets: a violated one is a finding, reported as a crash (libFuzzer keeps the
/// input), never as an exception the target might confuse with the reader's documented error.

#include <Eigen/Core>

namespace topomap::fuzz {

inline void require(bool condition) {
  if (!condition) __builtin_trap();
}

template <typename Derived>
void require_finite(const Eigen::DenseBase<Derived>& values) {
  require(values.allFinite());
}

}  // namespace topomap::fuzz
