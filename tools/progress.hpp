#pragma once
/// \file
/// A progress line for long runs: frame i of N, frames per second, map counts, time left. On a terminal
/// it redraws one line; otherwise (logs, CI) it prints a line every 10 s.

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace topomap::tools {

class Progress {
 public:
  Progress(std::size_t total, bool quiet)
      : total_(total),
        quiet_(quiet),
        tty_(isatty(fileno(stderr)) != 0),
        start_(Clock::now()),
        last_(start_) {}

  void update(std::size_t done, std::size_t keyframes, std::size_t polytopes, std::size_t loops) {
    if (quiet_) return;
    const auto now = Clock::now();
    const double since_last = std::chrono::duration<double>(now - last_).count();
    if (done != total_ && since_last < (tty_ ? 0.5 : 10.0)) return;
    last_ = now;
    const double elapsed = seconds();
    const double fps = static_cast<double>(done) / std::max(elapsed, 1e-9);
    const double left = fps > 0 ? static_cast<double>(total_ - done) / fps : 0.0;
    std::fprintf(stderr,
                 "%sframe %zu of %zu, %.1f frames/s, %zu keyframes, %zu polytopes, %zu loops, %.0f s left%s",
                 tty_ ? "\r" : "", done, total_, fps, keyframes, polytopes, loops, left, tty_ ? "   " : "\n");
    std::fflush(stderr);
  }

  void done() const {
    if (!quiet_ && tty_) std::fprintf(stderr, "\n");
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  bool quiet_, tty_;
  Clock::time_point start_, last_;
};

}  // namespace topomap::tools
