// Atomic write and whole-file read of map files.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/error.hpp"
#include "mapping/map_file.hpp"

namespace topomap::mapping {

namespace {

std::string system_error(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

void write_all(int fd, const std::string& bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw io::IoError(path, system_error("cannot write"));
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

}  // namespace

void save_map(const std::string& path, const TopoMap& map, const MapSaveOptions& options) {
  const std::string bytes = encode_map(map, options);
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  const std::string temporary_prefix = "." + target.filename().string() + ".tmp-";
  const std::filesystem::path temporary = folder / (temporary_prefix + std::to_string(::getpid()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw io::IoError(path, system_error("cannot create " + temporary.string()));
  try {
    write_all(fd, bytes, temporary.string());
    if (::fsync(fd) != 0) throw io::IoError(temporary.string(), system_error("fsync failed"));
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  if (::close(fd) != 0 || ::rename(temporary.c_str(), target.c_str()) != 0) {
    const std::string message = system_error("cannot replace it with " + temporary.string());
    ::unlink(temporary.c_str());
    throw io::IoError(path, message);
  }
  sync_folder(folder);
  remove_stale_temporaries(folder, temporary_prefix);
}

TopoMap load_map(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw io::IoError(path, "is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw io::IoError(path, "cannot determine its size: " + error.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::IoError(path, "cannot open for reading");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) throw io::IoError(path, "cannot read");
  return decode_map(bytes, path);
}

}  // namespace topomap::mapping
