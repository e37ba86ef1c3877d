#include "tools/build_frames.hpp"

#include <iostream>
#include <optional>

#include "tools/build_signals.hpp"
#include "tools/progress.hpp"

namespace topomap::tools {

namespace {

/// Skipped frames named one by one on the console; after that only counted (metrics.json, summary).
constexpr std::size_t kSkipLinesShown = 10;

struct Console {
  bool quiet = false;
  std::size_t skips_shown = 0;
  std::optional<Progress> progress;  ///< made at the first report, when the total is known
};

}  // namespace

mapping::SequenceCallbacks console_callbacks(bool quiet) {
  auto console = std::make_shared<Console>();
  console->quiet = quiet;
  mapping::SequenceCallbacks callbacks;
  callbacks.frames.progress = [console](const mapping::BuildProgress& p) {
    if (!console->progress) console->progress.emplace(p.frames_total.value_or(p.frames_done), console->quiet);
    if (p.finished)
      console->progress->done();
    else
      console->progress->update(p.frames_done, p.keyframes, p.polytopes, p.loops);
  };
  callbacks.frames.skipped = [console](const std::string& line) {
    ++console->skips_shown;
    if (console->skips_shown <= kSkipLinesShown) std::cerr << "\nskipped " << line << "\n";
    if (console->skips_shown == kSkipLinesShown)
      std::cerr << "further skipped frames are counted (metrics.json), not listed\n";
  };
  callbacks.frames.event = [quiet](const std::string& line) {
    if (!quiet) std::cerr << "\n" << line << "\n";
  };
  callbacks.frames.stop = [] { return stop_requested(); };  // a signal stops the run at the next check
  callbacks.message = [](const std::string& text) { std::cerr << text; };
  return callbacks;
}

}  // namespace topomap::tools
