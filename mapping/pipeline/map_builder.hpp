#pragma once
/// \file
/// The mapping pipeline as a library call: frames from a `FrameSource` (or given one at a time with
/// `add_frame`) go through the odometry fallback (`ScanOdometry`, for frames without a pose) and the
/// `KeyframeManager` (keyframes, polytopes, loop closure); unusable frames are skipped and counted, never
/// fatal. Progress is reported through a callback; `request_stop` (any thread) ends the run at the next
/// frame. `build_sequence` (build_sequence.hpp) adds the outputs of `topomap build` on top.

#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "io/kitti_sequence.hpp"
#include "mapping/config/config.hpp"
#include "mapping/odometry/scan_odometry.hpp"
#include "mapping/pipeline/frame_source.hpp"
#include "mapping/pipeline/keyframe_manager.hpp"

namespace topomap::mapping {

/// Where a run is, for a progress line or a user interface.
struct BuildProgress {
  std::size_t frames_done = 0;              ///< frames looked at so far (processed or skipped)
  std::optional<std::size_t> frames_total;  ///< frames the source had at the start, when it knows
  std::size_t frames_used = 0;              ///< frames that reached the map
  std::size_t keyframes = 0, polytopes = 0, loops = 0;
  double elapsed_s = 0.0;  ///< wall time since the run started, seconds
  bool finished = false;   ///< the last call of a run (its frames are done, or it was stopped)
};

/// What a run did with its frames: the outputs (trajectories, metrics.json) and the console use it.
struct FrameRun {
  std::vector<std::size_t> frames;    ///< positions in the source of the frames processed
  std::vector<double> times;          ///< their times, seconds
  io::Poses T_odom;                   ///< their odometry poses (lidar frame of the first pose)
  std::size_t unreadable = 0;         ///< frames whose scan could not be read (io::IoError)
  std::size_t out_of_memory = 0;      ///< frames whose reading or odometry ran out of memory
  std::size_t unobserved = 0;         ///< frames whose scan observed too little (why_unobserved)
  std::size_t dropped_nonfinite = 0;  ///< points with NaN or Inf coordinates, over the frames read
  std::string first_skip;             ///< the first skipped frame and why, for an error message
  std::string first_event;            ///< the first notable event of the manager (a polytope failure...)
  bool interrupted = false;           ///< a stop request ended the run with frames left
  /// The given odometry's calibrated scale (KeyframeManager, odometry_scale_calibration; 1 when off or
  /// for the lidar odometry): frames between keyframes are re-anchored with their motion scaled by it.
  double odometry_scale = 1.0;
  double odometry_yaw_per_m = 0.0;  ///< and its calibrated yaw drift, rad a metre (0 when off)
  double seconds = 0.0;             ///< wall time spent in run() and add_frame(), seconds
  /// CPU time of the process over the same spans, seconds: on a shared machine the wall time mostly
  /// measures the other users; this is the comparable figure (all of the process's threads).
  double cpu_seconds = 0.0;
};

/// The callbacks of a builder; each may be empty. They are called on the thread that runs the frames.
struct BuildCallbacks {
  /// After every frame that reached the map, and once with `finished` at the end of `run`.
  std::function<void(const BuildProgress&)> progress;
  /// A skipped frame, in words: "frame 3 (PATH): observed too little: ...".
  std::function<void(const std::string&)> skipped;
  /// A notable event of the keyframe manager (loop accepted, polytope failure), one line.
  std::function<void(const std::string&)> event;
  /// Asked between frames (and by build_sequence inside long phases); true stops as request_stop does.
  std::function<bool()> stop;
};

class MapBuilder {
 public:
  explicit MapBuilder(const MappingConfig& config, BuildCallbacks callbacks = {});

  /// Runs every frame of `source` until it has none left or a stop is requested; returns the counters.
  /// May be called again with another source (positions must keep increasing).
  const FrameRun& run(FrameSource& source);

  /// One frame given by the caller (online use): `frame.index` its position (increasing), cloud in the
  /// lidar frame (metres), `T_world_lidar` when known (else the odometry estimates it). Returns false when
  /// it was skipped (observed too little, out of memory; counted in the run). Query map() in between.
  /// Taken by value: std::move a frame that is not needed afterwards (no copy of its cloud).
  bool add_frame(io::Frame frame);

  /// Solves pending loops and brings the overlap edges up to date: call once, after the last frame.
  void finish();

  /// Asks the run to end at the next frame (a blocked FrameQueue wakes). Thread-safe; a signal handler should
  /// set a flag that `BuildCallbacks::stop` reads instead.
  void request_stop();
  bool stop_requested() const;

  const TopoMap& map() const { return manager_.map(); }
  TopoMap& map() { return manager_.map(); }
  const MappingStats& stats() const { return manager_.stats(); }
  /// What the odometry fallback did (frames registered, seconds, failures); zero when every frame had a pose.
  const OdometryStats& odometry_stats() const { return odometry_.stats(); }
  /// The accepted loop closures as (old, new) keyframe pairs, in the order they were accepted.
  const std::vector<std::pair<KeyframeId, KeyframeId>>& loops() const { return manager_.loops(); }
  const FrameRun& frames() const { return run_; }
  const MappingConfig& config() const { return config_; }

  /// Why a run made no polytope, with the counts and the first reason: "no polytope was made from
  /// SOURCE: 0 frames used, 0 unreadable, 3 observed too little, ...; first: ...".
  std::string why_no_polytope(const std::string& source) const;

 private:
  enum class Outcome { used, skipped };
  Outcome process(std::size_t index, const std::string& label, const std::function<io::Frame()>& read);
  void skip(std::size_t& counter, const std::string& line);
  BuildProgress progress(std::optional<std::size_t> total, std::size_t done, bool finished) const;

  MappingConfig config_;
  BuildCallbacks callbacks_;
  KeyframeManager manager_;
  ScanOdometry odometry_;
  FrameRun run_;
  std::size_t added_ = 0;  ///< frames given to add_frame (used or skipped)
  std::atomic<bool> stop_{false};
  std::mutex source_mutex_;  ///< guards running_ against request_stop from another thread
  FrameSource* running_ = nullptr;
};

}  // namespace topomap::mapping
