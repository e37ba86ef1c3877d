#pragma once
/// \file
/// A small, fully specified random number generator, so that a seed gives the same world, scans and drift
/// on every compiler and standard library (std:: distributions are implementation-defined).

#include <cmath>
#include <cstdint>

namespace topomap::simulate {

/// SplitMix64 (Steele, Lea, Flood 2014): 64-bit state, one multiply-xorshift mix per draw.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  /// An independent stream for (seed, stream id): e.g. one per frame, so that frames can be simulated
  /// in any order on any number of threads and still give the same result.
  static Rng stream(std::uint64_t seed, std::uint64_t stream_id) {
    Rng mixer(seed ^ (0x9e3779b97f4a7c15ULL * (stream_id + 1)));
    return Rng(mixer.next());
  }

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }
  /// +1 or -1 with equal probability.
  double sign() { return chance(0.5) ? 1.0 : -1.0; }

  /// Standard normal (Box-Muller; the second value is discarded to keep the state simple).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace topomap::simulate
