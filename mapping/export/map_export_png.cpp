// Rendering an SVG picture to PNG with rsvg-convert, through pipes: no file but the PNG is ever written.
#include "mapping/export/map_export_png.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace topomap::mapping {

namespace {

/// The pipe ends of a child's stdin, stdout and stderr, closed on destruction.
struct Pipes {
  int fd[3][2] = {{-1, -1}, {-1, -1}, {-1, -1}};
  explicit Pipes(const std::string& output) {
    for (auto& p : fd)
      if (pipe2(p, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string(output + ": pipe: ") + std::strerror(errno));
  }
  ~Pipes() {
    for (auto& p : fd)
      for (int& end : p) close_end(end);
  }
  static void close_end(int& end) {
    if (end >= 0) ::close(end);
    end = -1;
  }
};

/// While alive, writing to a pipe whose reader has gone fails with EPIPE instead of killing the process.
struct IgnoreSigpipe {
  struct sigaction saved {};
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, &saved);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &saved, nullptr); }
};

/// The first bytes of every PNG file.
constexpr char kPngSignature[] = "\x89PNG\r\n\x1a\n";

}  // namespace

std::string png_of_svg(const std::string& svg, const std::string& output, const std::string& picture) {
  Pipes pipes(output);
  int(&in)[2] = pipes.fd[0];
  int(&out)[2] = pipes.fd[1];
  int(&err)[2] = pipes.fd[2];
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  std::string program = "rsvg-convert", format = "--format=png";
  char* argv[] = {program.data(), format.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "rsvg-convert", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    throw std::runtime_error(
        output + ": needs rsvg-convert (Debian package librsvg2-bin), which could not be started: " +
        std::strerror(spawned));
  }
  Pipes::close_end(in[0]);
  Pipes::close_end(out[1]);
  Pipes::close_end(err[1]);
  const IgnoreSigpipe ignore_sigpipe;
  fcntl(in[1], F_SETFL, O_NONBLOCK);
  std::string bytes, messages;
  std::size_t written = 0;
  if (svg.empty()) Pipes::close_end(in[1]);
  // Feed stdin and drain stdout and stderr together: either pipe filling up would otherwise stall both.
  while (out[0] >= 0 || err[0] >= 0) {
    pollfd fds[3] = {{in[1], POLLOUT, 0}, {out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
    if (::poll(fds, 3, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (in[1] >= 0 && (fds[0].revents & (POLLOUT | POLLERR | POLLHUP)) != 0) {
      const ssize_t n = ::write(in[1], svg.data() + written, svg.size() - written);
      if (n > 0) written += static_cast<std::size_t>(n);
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == svg.size()) Pipes::close_end(in[1]);
    }
    for (int k = 1; k < 3; ++k) {
      int& fd = k == 1 ? out[0] : err[0];
      if (fd < 0 || (fds[k].revents & (POLLIN | POLLERR | POLLHUP)) == 0) continue;
      char buffer[65536];
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n > 0) {
        (k == 1 ? bytes : messages).append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        Pipes::close_end(fd);
      }
    }
  }
  Pipes::close_end(in[1]);  // a renderer still reading its input now sees the end of it
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool exited = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!exited || bytes.compare(0, sizeof kPngSignature - 1, kPngSignature) != 0) {
    while (!messages.empty() && messages.back() == '\n') messages.pop_back();
    const std::string how = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                            : !exited           ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                : "its output is not a PNG";
    throw std::runtime_error(output + ": rsvg-convert could not render " + picture + " (" + how +
                             (messages.empty() ? "" : ": " + messages) + "); nothing was written");
  }
  return bytes;
}

}  // namespace topomap::mapping
