#pragma once
/// \file
/// Runs build/bin/topomap as a user would, for tests of what the program does with bad input: its exit
/// status, whether a signal ended it, how long it ran, and what it printed. Optionally with a file size
/// limit (RLIMIT_FSIZE, SIGXFSZ ignored): a write past it fails with EFBIG as on a full disk.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace topomap::testing {

struct CliRun {
  int exit_code = -1;      ///< when the program exited
  int signal = 0;          ///< the signal that ended it, 0 when it exited
  bool timed_out = false;  ///< killed after kCliTimeout
  double seconds = 0.0;    ///< wall time
  std::string out, err;    ///< standard output and error
  std::string command;     ///< for messages
};

/// A run longer than this is killed (a hang must fail the test, not stall it), seconds.
constexpr double kCliTimeout = 30.0;

inline std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The names in `folder`, hidden temporaries included.
inline std::set<std::string> names_in(const std::filesystem::path& folder) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    names.insert(e.path().filename().string());
  return names;
}

/// Runs `topomap ARGS...` with stdin from /dev/null and stdout and stderr captured in files of `scratch`
/// (a folder the test does not inspect). `file_limit_bytes` > 0 limits the size of files it writes;
/// `path_variable`, when given, replaces PATH (to run it with a fake or without an external program).
inline CliRun run_topomap(const std::vector<std::string>& args, const std::filesystem::path& scratch,
                          rlim_t file_limit_bytes = 0, const char* path_variable = nullptr) {
  CliRun run;
  std::vector<std::string> strings = {std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap"};
  strings.insert(strings.end(), args.begin(), args.end());
  for (const std::string& s : strings) run.command += (run.command.empty() ? "" : " ") + s;
  std::vector<char*> argv;
  for (std::string& s : strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e)
    if (path_variable == nullptr || std::string(*e).rfind("PATH=", 0) != 0) environment.emplace_back(*e);
  if (path_variable != nullptr) environment.push_back(std::string("PATH=") + path_variable);
  std::vector<char*> envp;
  for (std::string& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::filesystem::create_directories(scratch);
  const std::string out_path = (scratch / "stdout").string(), err_path = (scratch / "stderr").string();
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) _exit(127);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    signal(SIGXFSZ, file_limit_bytes > 0 ? SIG_IGN : SIG_DFL);
    if (file_limit_bytes > 0) {
      rlimit limit{file_limit_bytes, file_limit_bytes};
      setrlimit(RLIMIT_FSIZE, &limit);
    }
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done < 0) break;
    if (elapsed > kCliTimeout && !run.timed_out) {
      run.timed_out = true;
      kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  run.out = read_all(out_path);
  run.err = read_all(err_path);
  return run;
}

}  // namespace topomap::testing
