#pragma once
/// \file
/// A full disk, simulated: while a FileSizeLimit is alive, files of this process cannot grow past the given
/// size (RLIMIT_FSIZE), and a write beyond fails with EFBIG as it would with no space left. SIGXFSZ is
/// ignored meanwhile, so that the failure is an error the code under test must handle, not a signal.

#include <sys/resource.h>

#include <csignal>

namespace topomap::testing {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limited = saved_;
    limited.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limited);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*handler_)(int) = nullptr;
};

}  // namespace topomap::testing
