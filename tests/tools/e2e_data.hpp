#pragma once
/// \file
/// The simulated sequence and the maps that the end-to-end and interruption tests read, produced once
/// per ctest run: ctest's setup tests (tests/tools/CMakeLists.txt) run `prepare_e2e DIR PART` and give DIR
/// to the test programs in TOPOMAP_E2E_DIR. A test program run by hand, without that variable, prepares
/// what it needs in a scratch folder of its own.
///
/// Layout of DIR:
///   seq/             850 frames: one lap of the built-in 606 m loop plus 93 frames of revisit (seed 3)
///   out/             `topomap build` of all of seq/ with its drifting odometry (poses_odometry.txt)
///   short/           frames 0..kShortLast on the true poses: what an uninterrupted run of the interruption
///                    test writes
///   previous/        frames kPreviousFirst..kPreviousLast on the true poses: the map present before an
///                    interrupted build (other frames, so that no map of frames 0..k can equal it)
///   short.seconds    wall time of the short build, seconds
///   PART.done        written last by each part; PART.log holds the program's output

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace topomap::e2e {

namespace fs = std::filesystem;

constexpr std::size_t kSequenceFrames = 850;
constexpr std::size_t kShortLast = 349;
constexpr std::size_t kPreviousFirst = 400;
constexpr std::size_t kPreviousLast = 499;

inline std::string topomap_program() {
  return std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap";
}

/// Starts `topomap ARGS...` as a child process, its standard output and error appended to `log`.
/// Returns its pid, or -1 when it cannot be started.
inline pid_t spawn_topomap(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv_strings = {topomap_program()};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // Default dispositions and no blocked signal, whatever this process inherited (a shell's background job
  // ignores SIGINT): the child meets a signal as when started from a terminal.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t signals;
  sigemptyset(&signals);
  posix_spawnattr_setsigmask(&attributes, &signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &signals);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

/// Waits for the child; returns its wait status (see WIFEXITED, WTERMSIG), or -1.
inline int wait_child(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return status;
}

/// "exit code N", "killed by signal N" or "not started", for messages.
inline std::string describe_status(int status) {
  if (status == -1) return "not started";
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

/// Runs `topomap ARGS...` to its end; true when it exits with code 0, else `error` says how it ended.
inline bool run_topomap(const std::vector<std::string>& args, const std::string& log, std::string* error) {
  const pid_t pid = spawn_topomap(args, log);
  const int status = pid < 0 ? -1 : wait_child(pid);
  if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  std::string command = "topomap";
  for (const auto& a : args) command += " " + a;
  *error = command + ": " + describe_status(status) + " (output in " + log + ")";
  return false;
}

/// `topomap build` of frames first..last of seq/ into `out`: with the drifting odometry and the evaluation
/// against the ground truth (the full map), or, for the interruption test, on the true poses (no
/// evaluation after the frames, so that most of the run is spent on frames).
inline std::vector<std::string> build_args(const fs::path& dir, const fs::path& out, std::size_t first,
                                           std::size_t last, bool odometry) {
  const std::string seq = (dir / "seq").string();
  std::vector<std::string> args = {"build", seq, "--out", out.string(), "--quiet"};
  if (odometry) {
    args.push_back("--poses");
    args.push_back(seq + "/poses_odometry.txt");
  }
  if (first != 0) {
    args.push_back("--first");
    args.push_back(std::to_string(first));
  }
  if (last != kSequenceFrames - 1) {
    args.push_back("--last");
    args.push_back(std::to_string(last));
  }
  return args;
}

/// The build of an interruption case: frames 0..kShortLast on the true poses.
inline std::vector<std::string> short_build_args(const fs::path& dir, const fs::path& out) {
  return build_args(dir, out, 0, kShortLast, false);
}

enum class Part { sequence, map, interrupt };

inline std::string part_name(Part part) {
  switch (part) {
    case Part::sequence:
      return "sequence";
    case Part::map:
      return "map";
    case Part::interrupt:
      return "interrupt";
  }
  return "";
}

inline bool is_prepared(const fs::path& dir, Part part) {
  return fs::exists(dir / (part_name(part) + ".done"));
}

/// Produces `part` in `dir` (map and interrupt need sequence first), replacing what was there.
/// Returns false with `error` set when a run of the program fails.
inline bool prepare(const fs::path& dir, Part part, std::string* error) {
  const std::string name = part_name(part);
  const std::string log = (dir / (name + ".log")).string();
  fs::create_directories(dir);
  fs::remove(dir / (name + ".done"));
  fs::remove(log);
  switch (part) {
    case Part::sequence:
      fs::remove_all(dir / "seq");
      if (!run_topomap({"simulate", "--out", (dir / "seq").string(), "--frames",
                        std::to_string(kSequenceFrames), "--trajectory", "builtin", "--seed", "3"},
                       log, error))
        return false;
      break;
    case Part::map:
      fs::remove_all(dir / "out");
      if (!run_topomap(build_args(dir, dir / "out", 0, kSequenceFrames - 1, true), log, error)) return false;
      break;
    case Part::interrupt: {
      fs::remove_all(dir / "short");
      fs::remove_all(dir / "previous");
      const auto start = std::chrono::steady_clock::now();
      if (!run_topomap(short_build_args(dir, dir / "short"), log, error)) return false;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::ofstream(dir / "short.seconds") << seconds << "\n";
      if (!run_topomap(build_args(dir, dir / "previous", kPreviousFirst, kPreviousLast, false), log, error))
        return false;
      break;
    }
  }
  std::ofstream(dir / (name + ".done")) << "done\n";
  return true;
}

/// The prepared folder: $TOPOMAP_E2E_DIR when it holds every part of `parts` (as under ctest), else
/// `scratch` after preparing the missing parts there. Returns an empty path with `error` set on failure.
inline fs::path prepared_folder(const std::vector<Part>& parts, const fs::path& scratch, std::string* error) {
  if (const char* shared = std::getenv("TOPOMAP_E2E_DIR")) {
    bool complete = is_prepared(shared, Part::sequence);
    for (Part p : parts) complete = complete && is_prepared(shared, p);
    if (complete) return shared;
  }
  if (!is_prepared(scratch, Part::sequence) && !prepare(scratch, Part::sequence, error)) return {};
  for (Part p : parts)
    if (!is_prepared(scratch, p) && !prepare(scratch, p, error)) return {};
  return scratch;
}

}  // namespace topomap::e2e
