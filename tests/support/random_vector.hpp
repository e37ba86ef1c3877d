#pragma once
/// \file
/// A random 3-vector whose coordinates are drawn x, then y, then z. `Eigen::Vector3d(d(rng), d(rng), d(rng))`
/// leaves the order to the compiler (GCC and clang differ), so the same seed gives other test data.

#include <Eigen/Core>

namespace topomap::testing {

template <class Distribution, class Rng>
Eigen::Vector3d random_vector(Distribution& d, Rng& rng) {
  const double x = d(rng);
  const double y = d(rng);
  const double z = d(rng);
  return {x, y, z};
}

}  // namespace topomap::testing
