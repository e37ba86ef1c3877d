#pragma once
/// \file
/// Output files that appear whole or not at all, and the checks made on paths before anything is read
/// or written. Every output of topomap goes through write_file_atomically, so a full disk, a signal or a
/// crash leaves the previous file byte-identical rather than truncated.

#include <string>
#include <string_view>
#include <vector>

namespace topomap::io {

/// Writes `bytes` to `path` atomically: a temporary file `.NAME.tmp-PID` in the same folder, write,
/// fsync, rename over `path`, fsync of the folder. Temporaries of dead runs with the same name are
/// removed afterwards. Throws IoError naming the file on failure; `path` is then unchanged and the
/// temporary removed.
void write_file_atomically(const std::string& path, std::string_view bytes);

/// One output file of a group: its path and its whole contents.
struct FileContents {
  std::string path;
  std::string bytes;
};

/// Writes a group of files that belong together (a map and the metrics of the run that made it): every
/// temporary is written and flushed first, and only when all are on disk are they renamed over their
/// targets, one after the other, with SIGINT, SIGTERM, SIGHUP and SIGQUIT deferred (recorded, then raised
/// again) until the last rename.
/// A failure while writing (a full disk) leaves every target unchanged; a signal cannot leave some files
/// of the new run beside some of the old. (SIGKILL or a power cut within the microseconds of the renames
/// still can: the renames are not one transaction.) Throws IoError naming the file.
void write_files_atomically(const std::vector<FileContents>& files);

namespace detail {
/// Test seam: when set, called after each rename of write_files_atomically (a test raises a signal there).
extern void (*between_renames_for_tests)();
}  // namespace detail

/// Throws IoError unless `path` names an existing regular file (or a symbolic link to one). Decided with
/// stat(), never open(): a FIFO or device would block or stream forever. The message says what `path`
/// is instead (missing, a directory, a FIFO, a device, a socket). `what` names the role ("scan",
/// "pose graph", ...) for the message.
void require_regular_file(const std::string& path, std::string_view what = "input");

/// One named path of a command: its role ("--svg", "map", ...) and the path as given.
struct NamedPath {
  std::string role;
  std::string path;
};

/// Throws std::invalid_argument when an output is the same file as an input or as another output
/// (compared after resolving '.', '..' and symbolic links; outputs need not exist yet), naming both
/// roles. Called before anything is written.
void require_distinct_paths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

}  // namespace topomap::io
