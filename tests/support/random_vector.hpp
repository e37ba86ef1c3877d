#pragma once
/// \file
/// A random 3-vector whose coordinates are drawn in a fixed order. `Eigen::Vector3d(d(rng), d(rng), d(rng))`
/// leaves the order to the compiler (GCC and clang differ), so the same seed gave other test data. The
/// order here is z, then y, then x: what GCC did, so that the data the tests were written against keep
/// their values.

#include <Eigen/Core>

namespace topomap::testing {

template <class Distribution, class Rng>
Eigen::Vector3d random_vector(Distribution& d, Rng& rng) {
  const double z = d(rng);
  const double y = d(rng);
  const double x = d(rng);
  return {x, y, z};
}

}  // namespace topomap::testing
