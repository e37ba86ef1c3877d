#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "io/error.hpp"

namespace topomap::io {

void (*detail::between_renames_for_tests)() = nullptr;

namespace {

std::string system_error(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

/// Writes all of `bytes` to `fd`, the temporary file of `path`; the error names both.
void write_all(int fd, std::string_view bytes, const std::string& path, const std::string& temporary) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw IoError(path, system_error("cannot write (byte " + std::to_string(done) + " of " +
                                       std::to_string(bytes.size()) + " into " + temporary +
                                       "; the previous file is unchanged)"));
    }
    done += static_cast<std::size_t>(n);
  }
}

/// Makes the rename durable: the folder's entry is flushed too (best effort where folders cannot be opened).
void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

/// Removes `prefix`PID files in `folder` whose process is gone: a run killed between writing its temporary
/// file and the rename leaves one. Best effort; a file of a live process (or an unreadable name) stays.
void remove_stale_temporaries(const std::filesystem::path& folder, const std::string& prefix) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH)
      std::filesystem::remove(entry.path(), error);
  }
}

std::string describe_file_type(const struct stat& info) {
  if (S_ISDIR(info.st_mode)) return "is a directory, not a file";
  if (S_ISFIFO(info.st_mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)) return "is a device, not a regular file";
  if (S_ISSOCK(info.st_mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

/// The path as the file system resolves it; for a path that does not exist yet, its existing parent
/// resolved and the rest appended (std::filesystem::weakly_canonical).
std::filesystem::path resolved(const std::string& path) {
  std::error_code error;
  std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path), error);
  return error ? std::filesystem::absolute(path).lexically_normal() : p;
}

}  // namespace

namespace {

/// A file written in full to its temporary, not yet renamed over its target.
struct Staged {
  std::filesystem::path target, folder, temporary;
  std::string temporary_prefix;
};

/// Writes `bytes` to the temporary file of `path` and flushes it; throws IoError (the temporary removed).
Staged stage(const std::string& path, std::string_view bytes) {
  Staged s;
  s.target = path;
  s.folder = s.target.has_parent_path() ? s.target.parent_path() : ".";
  s.temporary_prefix = "." + s.target.filename().string() + ".tmp-";
  s.temporary = s.folder / (s.temporary_prefix + std::to_string(::getpid()));
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
    throw IoError(path, "cannot be written: it " + describe_file_type(info));
  const int fd = ::open(s.temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(path, system_error("cannot create the temporary file " + s.temporary.string()));
  try {
    write_all(fd, bytes, path, s.temporary.string());
    if (::fsync(fd) != 0) throw IoError(path, system_error("fsync of " + s.temporary.string() + " failed"));
  } catch (...) {
    ::close(fd);
    ::unlink(s.temporary.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const std::string message = system_error("cannot close " + s.temporary.string());
    ::unlink(s.temporary.c_str());
    throw IoError(path, message);
  }
  return s;
}

/// Renames the temporary over the target; throws IoError (the temporary removed, the target unchanged).
void commit(const Staged& s) {
  if (::rename(s.temporary.c_str(), s.target.c_str()) != 0) {
    const std::string message = system_error("cannot replace it with " + s.temporary.string());
    ::unlink(s.temporary.c_str());
    throw IoError(s.target.string(), message);
  }
}

void tidy(const Staged& s) {
  sync_folder(s.folder);
  remove_stale_temporaries(s.folder, s.temporary_prefix);
}

/// The signals that end a run. While a SignalDefer lives, each of them is only recorded (process-wide:
/// sigaction, not a thread's mask, so a worker thread cannot take the signal either); its end restores
/// the previous actions and raises what was recorded, which then does what it would have done.
constexpr int kEndingSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
volatile std::sig_atomic_t deferred[sizeof(kEndingSignals) / sizeof(int)] = {};

extern "C" void record_signal(int signal) {
  for (std::size_t k = 0; k < sizeof(kEndingSignals) / sizeof(int); ++k)
    if (kEndingSignals[k] == signal) deferred[k] = 1;
}

class SignalDefer {
 public:
  SignalDefer() {
    struct sigaction record {};
    record.sa_handler = record_signal;
    sigemptyset(&record.sa_mask);
    for (std::size_t k = 0; k < kCount; ++k) {
      deferred[k] = 0;
      ::sigaction(kEndingSignals[k], &record, &previous_[k]);
    }
  }
  ~SignalDefer() {
    for (std::size_t k = 0; k < kCount; ++k) ::sigaction(kEndingSignals[k], &previous_[k], nullptr);
    for (std::size_t k = 0; k < kCount; ++k)
      if (deferred[k]) ::raise(kEndingSignals[k]);
  }
  SignalDefer(const SignalDefer&) = delete;
  SignalDefer& operator=(const SignalDefer&) = delete;

 private:
  static constexpr std::size_t kCount = sizeof(kEndingSignals) / sizeof(int);
  struct sigaction previous_[kCount] {};
};

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
  const Staged staged = stage(path, bytes);
  commit(staged);
  tidy(staged);
}

void write_files_atomically(const std::vector<FileContents>& files) {
  std::vector<Staged> staged;
  try {
    for (const FileContents& file : files) staged.push_back(stage(file.path, file.bytes));
  } catch (...) {
    for (const Staged& s : staged) ::unlink(s.temporary.c_str());
    throw;
  }
  {
    const SignalDefer no_signal_between_renames;
    for (std::size_t k = 0; k < staged.size(); ++k) {
      try {
        commit(staged[k]);
        if (detail::between_renames_for_tests) detail::between_renames_for_tests();
      } catch (...) {
        for (std::size_t j = k + 1; j < staged.size(); ++j) ::unlink(staged[j].temporary.c_str());
        throw;
      }
    }
  }
  for (const Staged& s : staged) tidy(s);
}

void require_regular_file(const std::string& path, std::string_view what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    throw IoError(path, std::string("cannot open the ") + std::string(what) + ": " +
                            (errno == ENOENT ? "no such file" : std::strerror(errno)));
  }
  if (!S_ISREG(info.st_mode)) {
    throw IoError(path,
                  std::string("cannot read the ") + std::string(what) + ": it " + describe_file_type(info));
  }
}

void require_distinct_paths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::filesystem::path out = resolved(outputs[i].path);
    for (const NamedPath& in : inputs) {
      if (resolved(in.path) == out) {
        throw std::invalid_argument(outputs[i].role + " " + outputs[i].path + " is the same file as the " +
                                    in.role + " " + in.path + ": refusing to overwrite an input");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (resolved(outputs[j].path) == out) {
        throw std::invalid_argument(outputs[j].role + " and " + outputs[i].role + " are the same file (" +
                                    outputs[i].path + "): give each output its own path");
      }
    }
  }
}

}  // namespace topomap::io
