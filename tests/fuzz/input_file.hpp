#pragma once
/// \file
/// A scratch file for fuzz targets whose reader takes only a path: created once per process, rewritten
/// with every input, removed at exit.

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace topomap::fuzz {

class InputFile {
 public:
  /// A fresh file named after `stem` in $TMPDIR, else /dev/shm, else /tmp; one per process, so parallel
  /// jobs never share one. /dev/shm is memory: on a disk, rewriting the file costs 50 times the reading.
  explicit InputFile(const std::string& stem) {
    std::string pattern = folder() + "/" + stem + "_XXXXXX";
    fd_ = ::mkstemp(pattern.data());
    path_ = pattern;
    if (fd_ < 0) die("cannot create a scratch file");
  }
  ~InputFile() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  /// Replaces the file's content with the input; returns its path.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0) die("cannot truncate the scratch file");
    for (std::size_t done = 0; done < size;) {
      const ssize_t n = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      if (n <= 0) die("cannot write the scratch file");
      done += static_cast<std::size_t>(n);
    }
    return path_;
  }

 private:
  static std::string folder() {
    const char* dir = std::getenv("TMPDIR");
    if (dir != nullptr && *dir != '\0') return dir;
    return ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  }

  // Not a finding of the reader: the machine is out of disk or /tmp is unwritable; stop loudly.
  [[noreturn]] void die(const char* message) const {
    std::fprintf(stderr, "fuzz InputFile %s: %s\n", path_.c_str(), message);
    std::abort();
  }

  int fd_ = -1;
  std::string path_;
};

}  // namespace topomap::fuzz
