#include "tools/build_frames.hpp"

#include <iostream>
#include <new>
#include <stdexcept>

#include "io/error.hpp"
#include "tools/build_signals.hpp"
#include "tools/progress.hpp"

namespace topomap::tools {

namespace {

/// Skipped frames named one by one on the console; after that only counted (metrics.json, summary).
constexpr std::size_t kSkipLinesShown = 10;

class SkipLog {
 public:
  explicit SkipLog(FrameRun& run) : run_(run) {}
  void skip(std::size_t& counter, const std::string& line) {
    ++counter;
    if (run_.first_skip.empty()) run_.first_skip = line;
    ++shown_;
    if (shown_ <= kSkipLinesShown) std::cerr << "\nskipped " << line << "\n";
    if (shown_ == kSkipLinesShown)
      std::cerr << "further skipped frames are counted (metrics.json), not listed\n";
  }

 private:
  FrameRun& run_;
  std::size_t shown_ = 0;
};

}  // namespace

FrameRun run_frames(const io::KittiSequence& sequence, std::size_t first, std::size_t last,
                    const mapping::MappingConfig& config, mapping::ScanOdometry& odometry,
                    mapping::KeyframeManager& manager, bool quiet) {
  FrameRun run;
  SkipLog log(run);
  Progress progress(last - first + 1, quiet);
  std::size_t i = first;  // after the loop: the first frame not looked at
  for (; i <= last && !stop_requested(); ++i) {
    const std::string name = "frame " + std::to_string(i) + " (" + sequence.scan_path(i) + ")";
    io::Frame frame;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    try {
      frame = sequence.read(i);
      run.dropped_nonfinite += frame.cloud.dropped_nonfinite;
      const std::string why = mapping::why_unobserved(frame.cloud.points, config);
      if (!why.empty()) {
        // An empty, all-NaN or all-zero scan measured nothing: a polytope on it would be the whole box.
        log.skip(run.unobserved, name + ": observed too little: " + why);
        continue;
      }
      T = frame.T_world_lidar ? *frame.T_world_lidar : odometry.add(frame.cloud.points);
    } catch (const io::IoError& e) {
      // One bad scan in a long sequence costs that frame, not the run.
      log.skip(run.unreadable, "frame " + std::to_string(i) + ": " + e.what());
      continue;
    } catch (const std::bad_alloc&) {
      log.skip(run.out_of_memory, name + ": out of memory reading or registering the scan");
      continue;
    } catch (const std::length_error& e) {
      log.skip(run.out_of_memory, name + ": too large to hold in memory (" + e.what() + ")");
      continue;
    }
    manager.add_frame(i, frame.time, frame.cloud.points, T);
    run.frames.push_back(i);
    run.times.push_back(frame.time);
    run.T_odom.push_back(T);
    const auto& map = manager.map();
    progress.update(i - first + 1, map.keyframes.size(), map.polytopes.size(),
                    manager.stats().loops_accepted);
  }
  progress.done();
  run.seconds = progress.seconds();
  // Interrupted means frames were left: a signal after the last frame changes nothing here.
  run.interrupted = i <= last;
  return run;
}

}  // namespace topomap::tools
