#include "mapping/pipeline/keyframe_manager.hpp"

#include <chrono>
#include <new>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "mapping/geometry/connectivity.hpp"
#include "mapping/geometry/reproject.hpp"
#include "mapping/odometry/voxel_filter.hpp"
#include "mapping/pipeline/odometry_scale.hpp"
#include "mapping/pipeline/polytope_factory.hpp"
#include "mapping/place/loop_closure.hpp"
#include "mapping/place/ring_key_index.hpp"
#include "polytope/observation.hpp"
#include "posegraph/pose_graph.hpp"
#include "posegraph/solver.hpp"

#ifdef TOPOMAP_HAVE_OPENMP
#include <omp.h>
#endif

namespace topomap::mapping {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Information of [translation; vec(q)] from standard deviations; vec(q) is half the rotation angle.
posegraph::Matrix6d information(double sigma_translation, double sigma_rotation) {
  posegraph::Matrix6d omega = posegraph::Matrix6d::Zero();
  const double sigma_q = 0.5 * sigma_rotation;
  omega.diagonal() << Eigen::Vector3d::Constant(1.0 / (sigma_translation * sigma_translation)),
      Eigen::Vector3d::Constant(1.0 / (sigma_q * sigma_q));
  return omega;
}

posegraph::RobustLoss loop_loss(const MappingConfig& config) {
  switch (config.loop_loss) {
    case LoopLoss::huber:
      return posegraph::RobustLoss::huber(config.loop_loss_scale);
    case LoopLoss::cauchy:
      return posegraph::RobustLoss::cauchy(config.loop_loss_scale);
    case LoopLoss::none:
      break;
  }
  return posegraph::RobustLoss::none();
}
}  // namespace

std::string why_unobserved(const std::vector<Eigen::Vector3d>& scan_local, const MappingConfig& config) {
  polytope::ObservationRule rule;
  rule.min_points = static_cast<std::size_t>(std::max(0, config.keyframe_min_points));
  rule.min_azimuth_coverage = config.keyframe_min_azimuth_coverage;
  // Points the polytope never sees (vehicle returns nearer than min_point_range) observe nothing either.
  rule.near_range_m = std::max(rule.near_range_m, config.min_point_range);
  return polytope::why_unobserved(polytope::observe(scan_local, Eigen::Vector3d::Zero(), rule.near_range_m),
                                  rule);
}

KeyframeManager::KeyframeManager(const MappingConfig& config, std::function<void(const std::string&)> log)
    : config_(config), log_(std::move(log)), graph_(std::make_unique<posegraph::PoseGraph>()) {
  config_.validate();
#ifdef TOPOMAP_HAVE_OPENMP
  // The solve's sparse Cholesky (CHOLMOD) parallelises with OpenMP over every core by default; on 485
  // keyframes that is a few ms of work, and with the cores shared its threads spin-wait at barriers for
  // far longer (full KITTI 00: about a fifth of the CPU time). Hold it to the solver's thread count.
  omp_set_num_threads(std::max(1, config_.solver_threads));
#endif
  if (config_.loop_descriptor) places_ = std::make_unique<PlaceDatabase>(scan_context_options(config_));
}

KeyframeManager::~KeyframeManager() = default;

bool KeyframeManager::needs_keyframe(const Eigen::Vector3d& position_world,
                                     const Eigen::Vector3d& velocity) const {
  if (!has_current_polytope_) return true;
  const MapPolytope& p = map_.polytopes[current_polytope_];
  // The margin is capped at half the polytope's depth at its own sensor position: a 3 m tall box leaves
  // 1.5 m above and below the sensor, and a larger margin would make a keyframe at every frame.
  const Eigen::Vector3d query = map_.keyframes[p.anchor].T_world_keyframe * p.query_local;
  const double depth = -(p.A_world * query - p.b_world).maxCoeff();
  const double margin = std::min(config_.exit_margin, 0.5 * depth);
  // Leave now, or be outside the polytope itself at the next frame at this velocity: the new keyframe
  // is then still inside the old polytope, so consecutive polytopes overlap.
  return !p.contains(position_world, -margin) || !p.contains(position_world + velocity);
}

void KeyframeManager::add_frame(std::size_t frame_index, double time,
                                const std::vector<Eigen::Vector3d>& scan_local,
                                const Eigen::Isometry3d& T_odom_lidar, bool odometry_from_lidar) {
  if (!scale_decided_) {
    // The lidar's own odometry measures metric motion from the same clouds: nothing to calibrate.
    scale_decided_ = true;
    if (config_.odometry_scale_calibration && !odometry_from_lidar) {
      ScaleLinkOptions options;
      options.max_bias = config_.odometry_scale_max_bias;
      scale_ = std::make_unique<ScaleCalibration>(options);
    }
  }
  ++stats_.frames;
  const Eigen::Isometry3d T_world_lidar = world_pose(T_odom_lidar);
  const Eigen::Vector3d position = T_world_lidar.translation();
  const Eigen::Vector3d velocity =
      stats_.frames > 1 ? Eigen::Vector3d(position - last_position_) : Eigen::Vector3d::Zero();
  last_position_ = position;
  if (needs_keyframe(position, velocity))
    make_keyframe(frame_index, time, scan_local, T_odom_lidar, T_world_lidar);
}

Eigen::Isometry3d KeyframeManager::world_pose(const Eigen::Isometry3d& T_odom_lidar) const {
  if (scale_ && (scale_->scale() != 1.0 || scale_->yaw_per_m() != 0.0) && !map_.keyframes.empty()) {
    // Dead reckoning from the last keyframe's pose with the odometry's motion calibrated. Uncalibrated,
    // T_world_odom_ * T_odom_lidar is the same (up to rounding) while the calibration is 1 and 0 from the
    // start; should a calibration fall back to them, the frames until the next solve are placed by the
    // last solve's correction, off by what the calibration had added since (small: it fell back because
    // it was within noise of nothing).
    const Keyframe& last = map_.keyframes.back();
    return last.T_world_keyframe * calibrated_motion(last.T_world_keyframe_odometry.inverse() * T_odom_lidar,
                                                     scale_->scale(), scale_->yaw_per_m());
  }
  return T_world_odom_ * T_odom_lidar;
}

void KeyframeManager::make_keyframe(std::size_t frame_index, double time,
                                    const std::vector<Eigen::Vector3d>& scan_local,
                                    const Eigen::Isometry3d& T_odom_lidar,
                                    const Eigen::Isometry3d& T_world_lidar) {
  const std::string unobserved = why_unobserved(scan_local, config_);
  if (!unobserved.empty()) {
    ++stats_.keyframes_unobserved;
    ++stats_.skipped["keyframe scan observed too little"];
    if (log_ && stats_.keyframes_unobserved <= 5)
      log_("frame " + std::to_string(frame_index) + ": no keyframe: " + unobserved);
    return;
  }
  Keyframe kf;
  kf.id = static_cast<KeyframeId>(map_.keyframes.size());
  kf.frame_index = frame_index;
  kf.time = time;
  kf.T_world_keyframe_odometry = T_odom_lidar;
  kf.T_world_keyframe = T_world_lidar;
  kf.points_local =
      voxel_downsample(scan_local, config_.voxel_size, config_.min_point_range, config_.max_point_range);
  map_.keyframes.push_back(std::move(kf));

  const auto start = Clock::now();
  MapPolytope polytope;
  PolytopeFailure failure;
  bool made = false;
  try {
    made = make_polytope(map_, map_.keyframes.back().id, scan_local, config_, polytope, failure);
  } catch (const std::bad_alloc&) {
    // One oversized scan costs its keyframe, not the run (the keyframe is dropped below).
    failure.reason =
        "out of memory generating the polytope of " + std::to_string(scan_local.size()) + " points";
  } catch (const std::length_error& e) {
    failure.reason = std::string("polytope too large to generate: ") + e.what();
  }
  stats_.polytope_seconds += seconds_since(start);
  if (!made) {
    // Drop the keyframe: the next frame tries again; the odometry chain stays intact.
    map_.keyframes.pop_back();
    ++stats_.polytope_failures;
    ++stats_.skipped["polytope generation failed"];
    if (log_ && stats_.polytope_failures <= 5)
      log_("frame " + std::to_string(frame_index) + ": " + failure.reason);
    return;
  }
  const Keyframe& added = map_.keyframes.back();
  graph_->add_node(added.id, added.T_world_keyframe);
  if (added.id > 0) {
    const Keyframe& prev = map_.keyframes[added.id - 1];
    const Eigen::Isometry3d T_prev_added =
        prev.T_world_keyframe_odometry.inverse() * added.T_world_keyframe_odometry;
    graph_->add_odometry_edge(
        prev.id, added.id, T_prev_added,
        information(config_.odometry_sigma_translation, config_.odometry_sigma_rotation));
    calibrate_scale(added, &T_prev_added);
  } else {
    calibrate_scale(added, nullptr);
  }
  current_polytope_ = polytope.id;
  has_current_polytope_ = true;
  map_.polytopes.push_back(std::move(polytope));
  if (places_) {
    const auto describe_start = Clock::now();
    places_->add(added.id, added.points_local);
    stats_.descriptor_seconds += seconds_since(describe_start);
  }
  if (config_.loop_closure && close_loops(added.id)) solve_and_deform();
}

void KeyframeManager::calibrate_scale(const Keyframe& added, const Eigen::Isometry3d* T_prev_added) {
  if (!scale_) return;
  const auto start = Clock::now();
  scale_->add_keyframe(added.points_local, T_prev_added);
  stats_.scale_seconds += seconds_since(start);
  stats_.scale_links = scale_->links_measured();
  stats_.scale_links_used = scale_->links_used();
  stats_.odometry_scale = scale_->scale();
  stats_.odometry_yaw_per_m = scale_->yaw_per_m();
}

bool KeyframeManager::close_loops(KeyframeId current) {
  const auto gather_start = Clock::now();
  const std::vector<LoopCandidate> candidates =
      gather_loop_candidates(map_, places_.get(), current, config_, &loops_);
  stats_.descriptor_seconds += seconds_since(gather_start);
  for (const LoopCandidate& candidate : candidates) {
    const KeyframeId old = candidate.keyframe;
    ++(candidate.seed.from_descriptor ? stats_.candidates_seeded : stats_.candidates_exhaustive);
    const auto start = Clock::now();
    LoopCheck check;
    std::optional<LoopClosure> loop;
    try {
      loop = verify_loop(map_, old, current, candidate.seed, config_, &check);
    } catch (const std::bad_alloc&) {
      ++stats_.skipped["loop verification out of memory"];  // a candidate lost, the map unchanged
    }
    stats_.registration_seconds += seconds_since(start);
    if (!loop) {
      ++stats_.loops_rejected;
      continue;
    }
    graph_->add_loop_edge(old, current, loop->T_old_new,
                          information(config_.loop_sigma_translation, config_.loop_sigma_rotation),
                          loop_loss(config_));
    loops_.emplace_back(old, current);
    ++stats_.loops_accepted;
    if (candidate.seed.from_descriptor) ++stats_.loops_from_descriptor;
    if (candidate.seed.from_descriptor && !candidate.by_position) ++stats_.loops_descriptor_only;
    if (log_) {
      std::ostringstream msg;
      msg << "loop: keyframe " << current << " -> " << old << " (frames "
          << map_.keyframes[current].frame_index << " -> " << map_.keyframes[old].frame_index << "), "
          << (candidate.seed.from_descriptor
                  ? "descriptor distance " + std::to_string(candidate.seed.descriptor_distance) +
                        (candidate.by_position ? "" : " (descriptor only)")
                  : std::string("by position"))
          << ", inliers " << check.inlier_ratio << " at RMSE " << check.inlier_rmse << " m";
      log_(msg.str());
    }
    return true;  // one verified loop per keyframe is enough to pull the graph in
  }
  return false;
}

namespace {
/// The graph with every loop's robust loss widened `factor` times (nearly least squares) and every
/// odometry edge calibrated (calibrated_motion: translation times `odometry_scale`, `yaw_per_m` turn).
posegraph::PoseGraph adjusted_copy(const posegraph::PoseGraph& graph, double factor, double odometry_scale,
                                   double yaw_per_m = 0.0) {
  posegraph::PoseGraph copy(graph.dimension());
  for (const auto& node : graph.nodes()) copy.add_node(node.id, node.T_world_node, node.fixed);
  for (posegraph::Edge edge : graph.edges()) {
    edge.loss.scale *= factor;
    if (edge.kind == posegraph::EdgeKind::kOdometry)
      edge.T_from_to = calibrated_motion(edge.T_from_to, odometry_scale, yaw_per_m);
    copy.add_edge(edge);
  }
  return copy;
}
}  // namespace

void KeyframeManager::solve_and_deform() {
  const auto start = Clock::now();
  posegraph::SolverOptions options;
  options.max_iterations = config_.solver_max_iterations;
  options.num_threads = config_.solver_threads;
  // A robust loss alone would treat the first loop, metres away from the drifted odometry, as an
  // outlier. So first solve with the losses widened (the loops pull the graph in), then with the
  // configured ones from there (a loop that disagrees with the others is then down-weighted, and left
  // out when its chi2 stays above loop_reject_chi2).
  // The given odometry's edges are solved calibrated; graph_ keeps them as measured.
  const double odometry_scale = scale_ ? scale_->scale() : 1.0;
  solved_scale_ = odometry_scale;
  std::optional<posegraph::PoseGraph> scaled;
  const double yaw_per_m = scale_ ? scale_->yaw_per_m() : 0.0;
  solved_yaw_ = yaw_per_m;
  if (odometry_scale != 1.0 || yaw_per_m != 0.0)
    scaled = adjusted_copy(*graph_, 1.0, odometry_scale, yaw_per_m);
  posegraph::PoseGraph& graph = scaled ? *scaled : *graph_;
  constexpr double kWidening = 100.0;
  posegraph::PoseGraph wide = adjusted_copy(graph, kWidening, 1.0);
  const posegraph::SolveSummary first = posegraph::solve(wide, options);
  if (first.usable) {
    for (const auto& node : wide.nodes()) graph.set_pose(node.id, node.T_world_node);
  }
  options.reject_loop_chi2 = config_.loop_reject_chi2;
  const posegraph::SolveSummary summary = posegraph::solve(graph, options);
  ++stats_.solves;
  stats_.loops_rejected_by_solve = summary.rejected_edges.size();
  if (!summary.usable) {
    ++stats_.skipped["pose-graph solve unusable: " + summary.message];
    return;
  }
  if (scaled) {
    for (const auto& node : scaled->nodes()) graph_->set_pose(node.id, node.T_world_node);
  }
  io::Poses poses;
  for (const auto& kf : map_.keyframes) poses.push_back(graph_->pose(kf.id));
  const ReprojectStats deform = reproject(map_, poses);
  stats_.deformation_points_inside += deform.points_inside;
  stats_.deformation_polytopes_unbuilt += deform.polytopes_unbuilt;
  if (log_)
    for (const std::string& reason : deform.unbuilt_reasons)
      log_(reason + " after the deformation; regenerating it");
  // Polytopes to test for overlaps again: new ones, regenerated ones, and those that moved more than the
  // threshold since their last test.
  std::vector<bool> changed(map_.polytopes.size(), true);
  unchecked_move_m_.resize(map_.polytopes.size(), 0.0);
  for (std::size_t i = 0; i < connected_polytopes_; ++i) {
    unchecked_move_m_[i] += deform.displacement_m[i];
    changed[i] = unchecked_move_m_[i] > config_.connectivity_update_threshold;
  }
  for (PolytopeId id : deform.violated) {
    changed[id] = true;
    PolytopeFailure failure;
    if (regenerate_polytope(map_, id, config_, failure)) {
      ++stats_.polytopes_repaired;
    } else {
      ++stats_.skipped["repair after deformation failed: polytope left with points inside"];
      if (log_) log_("polytope " + std::to_string(id) + ": repair failed: " + failure.reason);
    }
  }
  const Keyframe& last = map_.keyframes.back();
  T_world_odom_ = last.T_world_keyframe * last.T_world_keyframe_odometry.inverse();
  // A pair of polytopes that each moved at most the threshold since their pair was tested keeps its
  // edge (its depth stale by at most twice the threshold); finish() tests every pair.
  stats_.connectivity_pairs_tested +=
      update_connectivity_of(map_, config_.connectivity_min_depth, changed).box_pairs;
  for (std::size_t i = 0; i < changed.size(); ++i)
    if (changed[i]) unchecked_move_m_[i] = 0.0;
  connected_polytopes_ = map_.polytopes.size();
  stats_.solve_seconds += seconds_since(start);
}

void KeyframeManager::finish() {
  // The keyframes placed while the scale estimate was settling, and those since the last solve, take
  // the final scale: one more solve when it changed since the last (with or without loops).
  if (scale_ && (scale_->scale() != solved_scale_ || scale_->yaw_per_m() != solved_yaw_) &&
      map_.keyframes.size() > 1)
    solve_and_deform();
  update_connectivity(map_, config_.connectivity_min_depth);
}

}  // namespace topomap::mapping
