#include "posegraph/consistency_gate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "posegraph/chi2_statistics.hpp"
#include "posegraph/loop_cycles.hpp"
#include "posegraph/max_consistent_set.hpp"
#include "posegraph/odometry_chain.hpp"

namespace topomap::posegraph {

namespace {

using detail::kChi2Median1;
using detail::kChi2Median3;
using detail::kChi2Median6;
using detail::median;

/// The range of the fitted variance factors: below it an exactly consistent graph would call rounding
/// noise inconsistent; above it the information would be a billion times too confident in sigma.
constexpr double kMinScale = 1e-12;
constexpr double kMaxScale = 1e6;
/// Halvings of the log-range of the translation factor: a relative precision of 1e-7.
constexpr int kBisectionSteps = 40;
/// Pair cycles the translation factor is fitted on at most (evenly spaced among the candidates).
constexpr std::size_t kFitPairs = 2000;
/// max_chain_disagreement compares with at least this fraction of the median odometry step: a chain that
/// barely moved would call any noise a disagreement. A tenth, not a whole step: steps vary (sphere2500: a
/// median of 4.5 m, its survivor's two steps 1.1 m).
constexpr double kMinTravelledSteps = 0.1;

/// Prefix sums of the chain's step lengths (metres), and the median step length.
class ChainDistances {
 public:
  explicit ChainDistances(const OdometryChain& chain) : prefix_(chain.size(), 0.0) {
    std::vector<double> steps;
    for (std::size_t p = 1; p < chain.size(); ++p) {
      prefix_[p] = prefix_[p - 1];
      if (!chain.same_stretch(p - 1, p)) continue;  // no step across a break
      steps.push_back(chain.relative(p - 1, p).translation().norm());
      prefix_[p] += steps.back();
    }
    median_step_ = steps.empty() ? 0.0 : median(steps);
  }
  /// Distance travelled along the chain from node a to node b > a, metres.
  double travelled(std::size_t a, std::size_t b) const { return prefix_[b] - prefix_[a]; }
  double median_step() const { return median_step_; }

 private:
  std::vector<double> prefix_;
  double median_step_ = 0.0;
};

/// ConsistencyOptions::max_chain_disagreement: a loop within the window whose translation differs from the
/// chain's between its ends by more than that fraction of the distance travelled (kMinTravelledSteps at
/// least).
bool disagrees_with_short_chain(const OdometryChain& chain, const ChainDistances& distances,
                                const LoopEnds& loop, const ConsistencyOptions& options) {
  if (OdometryChain::steps(loop.a, loop.b) > options.window || !chain.same_stretch(loop.a, loop.b))
    return false;
  const double disagreement = (loop.Z.inverse() * chain.relative(loop.a, loop.b)).translation().norm();
  const double travelled =
      std::max(distances.travelled(loop.a, loop.b), kMinTravelledSteps * distances.median_step());
  if (!(travelled > 0.0)) return false;  // a chain that never moved gives no scale to compare with
  return disagreement > options.max_chain_disagreement * travelled;
}

}  // namespace

ConsistencyResult consistent_loops(const PoseGraph& graph, const ConsistencyOptions& options) {
  if (!(options.threshold >= 0.0 && std::isfinite(options.threshold)) || options.window == 0 ||
      !(options.max_chain_disagreement >= 0.0 && std::isfinite(options.max_chain_disagreement))) {
    throw std::invalid_argument(
        "consistency gate: need a finite threshold >= 0, a window >= 1 step and a finite "
        "max_chain_disagreement >= 0");
  }
  ConsistencyResult result;
  if (options.threshold == 0.0) return result;
  const OdometryChain chain(graph);
  const std::vector<LoopEnds> loops = loop_ends(graph);
  result.loops_tested = loops.size();
  if (loops.empty()) return result;

  // Candidate pairs: first ends and second ends each within the window, found by sorting on the first end.
  std::vector<std::size_t> order(loops.size());
  for (std::size_t k = 0; k < loops.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return loops[x].a < loops[y].a; });
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  for (std::size_t x = 0; x < order.size(); ++x) {
    const LoopEnds& i = loops[order[x]];
    for (std::size_t y = x + 1; y < order.size(); ++y) {
      const LoopEnds& j = loops[order[y]];
      if (j.a > i.a + options.window) break;
      if (OdometryChain::steps(i.b, j.b) <= options.window) candidates.emplace_back(order[x], order[y]);
    }
  }

  // The scale: the information matrices of real graphs misstate their noise by orders of magnitude, and
  // translation and rotation by different amounts (docs/algorithm.md), so both parts of every covariance
  // are scaled by factors fitted to the graph's own pair cycles (up to kFitPairs of them, evenly spaced).
  // The rotation factor makes their median rotation chi2 that of a chi-squared variable (a rotation block
  // depends on rotation variances alone); the translation factor (bisection on its logarithm: the chi2
  // falls as it grows) then does the same for their median full chi2. Pairs, because their chains are
  // short: a loop's chain back to a revisit is long, and its rotation drift's lever arm would explain any
  // translation. Without pairs, the loops' cycles with the chain give one factor for both. Medians are
  // robust to a minority of false loops.
  const bool planar = graph.dimension() == Dimension::kSE2;
  const std::size_t stride = std::max<std::size_t>(1, candidates.size() / kFitPairs);
  const std::size_t fit_pairs = candidates.size() / stride;
  std::vector<double> values;
  if (fit_pairs > 0) {
    for (std::size_t n = 0; n < fit_pairs; ++n) {
      const auto& [x, y] = candidates[n * stride];
      const double r = rotation_chi2(loop_pair_cycle(chain, loops[x], loops[y]), graph.dimension());
      if (std::isfinite(r)) values.push_back(r);
    }
  } else {
    for (const LoopEnds& loop : loops) {
      const double r = rotation_chi2(loop_chain_cycle(chain, loop), graph.dimension());
      if (std::isfinite(r)) values.push_back(r);
    }
  }
  CovarianceScale scale;
  scale.rotation =
      std::max(values.empty() ? 1.0 : median(values) / (planar ? kChi2Median1 : kChi2Median3), kMinScale);
  auto median_chi2 = [&](double translation) {
    values.clear();
    for (std::size_t n = 0; n < fit_pairs; ++n) {
      const auto& [x, y] = candidates[n * stride];
      const double c =
          loop_pair_chi2(chain, loops[x], loops[y], graph.dimension(), {translation, scale.rotation});
      if (std::isfinite(c)) values.push_back(c);
    }
    return values.empty() ? 0.0 : median(values);
  };
  if (fit_pairs > 0) {
    const double full_median = planar ? kChi2Median3 : kChi2Median6;
    double lo = std::log(kMinScale), hi = std::log(kMaxScale);
    for (int step = 0; step < kBisectionSteps; ++step) {
      const double mid = 0.5 * (lo + hi);
      (median_chi2(std::exp(mid)) > full_median ? lo : hi) = mid;
    }
    scale.translation = std::exp(0.5 * (lo + hi));
  } else {
    scale.translation = scale.rotation;  // no pair to fit on: one factor for both
  }
  result.scale = scale;
  const double limit = options.threshold;

  // A loop inconsistent with the chain between its own ends is rejected outright (the chain is trusted).
  std::vector<bool> rejected(loops.size(), false);
  const ChainDistances distances(chain);
  for (std::size_t k = 0; k < loops.size(); ++k) {
    // Not finite: untestable (ends in different stretches) and kept.
    const double c = loop_chain_chi2(chain, loops[k], graph.dimension(), scale);
    if (std::isfinite(c) && c > limit) {
      rejected[k] = true, ++result.chain_rejected;
    } else if (std::isfinite(c) && options.max_chain_disagreement > 0.0 &&
               disagrees_with_short_chain(chain, distances, loops[k], options)) {
      rejected[k] = true, ++result.chain_rejected, ++result.disagreement_rejected;
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> inconsistent;
  for (const auto& [x, y] : candidates) {
    if (rejected[x] || rejected[y]) continue;
    const double c = loop_pair_chi2(chain, loops[x], loops[y], graph.dimension(), scale);
    if (!std::isfinite(c)) continue;  // across a break of the chain: untested
    ++result.pairs_tested;
    if (c > limit) inconsistent.emplace_back(x, y);
  }
  result.pairs_inconsistent = inconsistent.size();

  // Keep the largest mutually consistent set: reject a minimum vertex cover of the inconsistent pairs.
  const VertexCover cover = vertex_cover(loops.size(), inconsistent, options.exact_limit);
  result.greedy_components = cover.greedy_components;
  for (const std::size_t k : cover.vertices) rejected[k] = true;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    if (rejected[k]) result.rejected.push_back(loops[k].edge);
  }
  std::sort(result.rejected.begin(), result.rejected.end());
  return result;
}

}  // namespace topomap::posegraph
