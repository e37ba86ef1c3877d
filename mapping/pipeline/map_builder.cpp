#include "mapping/pipeline/map_builder.hpp"

#include <ctime>
#include <new>
#include <stdexcept>

#include "io/error.hpp"

namespace topomap::mapping {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
/// CPU time of the whole process so far, seconds (every thread).
double process_cpu_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) return 0.0;
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

MapBuilder::MapBuilder(const MappingConfig& config, BuildCallbacks callbacks)
    : config_(config),
      callbacks_(std::move(callbacks)),
      manager_(config,
               [this](const std::string& line) {
                 if (run_.first_event.empty()) run_.first_event = line;
                 if (callbacks_.event) callbacks_.event(line);
               }),
      odometry_(config) {}

void MapBuilder::skip(std::size_t& counter, const std::string& line) {
  ++counter;
  if (run_.first_skip.empty()) run_.first_skip = line;
  if (callbacks_.skipped) callbacks_.skipped(line);
}

MapBuilder::Outcome MapBuilder::process(std::size_t index, const std::string& label,
                                        const std::function<io::Frame()>& read) {
  io::Frame frame;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  try {
    frame = read();
    run_.dropped_nonfinite += frame.cloud.dropped_nonfinite;
    const std::string why = why_unobserved(frame.cloud.points, config_);
    if (!why.empty()) {
      // An empty, all-NaN or all-zero scan measured nothing: a polytope on it would be the whole box.
      skip(run_.unobserved, label + ": observed too little: " + why);
      return Outcome::skipped;
    }
    T = frame.T_world_lidar ? *frame.T_world_lidar : odometry_.add(frame.cloud.points);
  } catch (const io::IoError& e) {
    // One bad scan in a long sequence costs that frame, not the run.
    skip(run_.unreadable, "frame " + std::to_string(index) + ": " + e.what());
    return Outcome::skipped;
  } catch (const std::bad_alloc&) {
    skip(run_.out_of_memory, label + ": out of memory reading or registering the scan");
    return Outcome::skipped;
  } catch (const std::length_error& e) {
    skip(run_.out_of_memory, label + ": too large to hold in memory (" + e.what() + ")");
    return Outcome::skipped;
  }
  manager_.add_frame(index, frame.time, frame.cloud.points, T, !frame.T_world_lidar);
  run_.frames.push_back(index);
  run_.times.push_back(frame.time);
  run_.T_odom.push_back(T);
  return Outcome::used;
}

BuildProgress MapBuilder::progress(std::optional<std::size_t> total, std::size_t done, bool finished) const {
  BuildProgress p;
  p.frames_done = done;
  p.frames_total = total;
  p.frames_used = run_.frames.size();
  p.keyframes = map().keyframes.size();
  p.polytopes = map().polytopes.size();
  p.loops = stats().loops_accepted;
  p.elapsed_s = run_.seconds;
  p.finished = finished;
  return p;
}

const FrameRun& MapBuilder::run(FrameSource& source) {
  {
    const std::lock_guard<std::mutex> lock(source_mutex_);
    running_ = &source;
  }
  const Clock::time_point start = Clock::now();
  const double before = run_.seconds;
  const double cpu_start = process_cpu_seconds(), cpu_before = run_.cpu_seconds;
  const std::optional<std::size_t> total = source.frames_left();
  std::size_t done = 0;
  while (!stop_requested()) {
    const std::optional<std::size_t> index = source.advance();
    if (!index) break;  // the end, or a live source woken by request_stop
    ++done;
    const std::string label = source.label();
    if (process(*index, label, [&source] { return source.read(); }) == Outcome::skipped) continue;
    run_.seconds = before + seconds_since(start);
    if (callbacks_.progress) callbacks_.progress(progress(total, done, false));
  }
  {
    const std::lock_guard<std::mutex> lock(source_mutex_);
    running_ = nullptr;
  }
  run_.seconds = before + seconds_since(start);
  run_.cpu_seconds = cpu_before + (process_cpu_seconds() - cpu_start);
  // Interrupted means frames were left (a live source always may have more): a stop after the last frame
  // of a finite source changes nothing.
  run_.interrupted = stop_requested() && source.frames_left().value_or(1) > 0;
  if (callbacks_.progress) callbacks_.progress(progress(total, done, true));
  return run_;
}

bool MapBuilder::add_frame(io::Frame frame) {
  const Clock::time_point start = Clock::now();
  const double cpu_start = process_cpu_seconds();
  const std::size_t index = frame.index;
  const Outcome outcome =
      process(index, "frame " + std::to_string(index), [&frame] { return std::move(frame); });
  run_.seconds += seconds_since(start);
  run_.cpu_seconds += process_cpu_seconds() - cpu_start;
  ++added_;
  if (outcome == Outcome::used && callbacks_.progress)
    callbacks_.progress(progress(std::nullopt, added_, false));
  return outcome == Outcome::used;
}

void MapBuilder::finish() {
  manager_.finish();
  run_.odometry_scale = manager_.stats().odometry_scale;
  run_.odometry_yaw_per_m = manager_.stats().odometry_yaw_per_m;
}

void MapBuilder::request_stop() {
  stop_ = true;
  const std::lock_guard<std::mutex> lock(source_mutex_);
  if (running_) running_->wake();
}

bool MapBuilder::stop_requested() const {
  return stop_ || (callbacks_.stop && callbacks_.stop());
}

std::string MapBuilder::why_no_polytope(const std::string& source) const {
  std::string why = "no polytope was made from " + source + ": " + std::to_string(run_.frames.size()) +
                    " frames used, " + std::to_string(run_.unreadable) + " unreadable, " +
                    std::to_string(run_.unobserved) + " observed too little, " +
                    std::to_string(run_.out_of_memory) + " too large for memory; " +
                    std::to_string(stats().polytope_failures) + " polytope generations failed";
  if (!run_.first_event.empty())
    why += "; first: " + run_.first_event;
  else if (!run_.first_skip.empty())
    why += "; first: " + run_.first_skip;
  return why;
}

}  // namespace topomap::mapping
