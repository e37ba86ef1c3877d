// `topomap export MAP [--ply FILE] [--svg FILE] [--png FILE] [--json FILE] [--poses optimised|odometry]`:
// views of a map file, and the whole map as JSON for planners (docs/formats.md). The PNG is the SVG rendered
// by rsvg-convert (librsvg2-bin), which must be installed. Every view is made in memory first and then
// written atomically (io::write_file_atomically): a failed render writes nothing, and a failed write leaves
// the previous file byte-identical.
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "mapping/export/map_export.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/query/map_json.hpp"
#include "tools/command_registry.hpp"

extern char** environ;

namespace {

namespace mp = topomap::mapping;

struct Options {
  std::string map, ply, svg, png, json;
  std::string poses = "optimised";
};

void report(const char* what, const std::string& path, const mp::ExportStats& stats) {
  std::cout << what << " " << path << ": " << stats.polytopes_drawn << " polytopes drawn";
  if (stats.side_by_side) std::cout << " (before and after deformation side by side)";
  std::cout << "\n";
  if (stats.polytopes_skipped > 0) {
    std::cout << "  skipped " << stats.polytopes_skipped << " that could not be rebuilt:\n";
    for (const std::string& why : stats.skipped) std::cout << "    " << why << "\n";
  }
}

/// The pipe ends of a child's stdin, stdout and stderr, closed on destruction.
struct Pipes {
  int fd[3][2] = {{-1, -1}, {-1, -1}, {-1, -1}};
  Pipes() {
    for (auto& p : fd)
      if (pipe2(p, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("--png: pipe: ") + std::strerror(errno));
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

/// Renders `svg` to PNG bytes with rsvg-convert, SVG on its stdin and PNG on its stdout, so that no file
/// is written but the PNG itself (atomically, by the caller). Started without a shell. `png` names the
/// output in messages.
std::string render_png(const std::string& svg, const std::string& png) {
  Pipes pipes;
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
        "--png " + png + ": needs rsvg-convert (Debian package librsvg2-bin), which could not be started: " +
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
    throw std::runtime_error("--png " + png + ": rsvg-convert could not render the top view (" + how +
                             (messages.empty() ? "" : ": " + messages) + "); nothing was written");
  }
  return bytes;
}

int run(const Options& o) {
  if (o.ply.empty() && o.svg.empty() && o.png.empty() && o.json.empty()) {
    throw std::invalid_argument(
        "nothing to export: give at least one of --ply FILE, --svg FILE, --png FILE, --json FILE");
  }
  const mp::PoseSet poses = mp::parse_pose_set(o.poses, "--poses");
  std::vector<topomap::io::NamedPath> outputs;
  if (!o.ply.empty()) outputs.push_back({"--ply", o.ply});
  if (!o.svg.empty()) outputs.push_back({"--svg", o.svg});
  if (!o.png.empty()) outputs.push_back({"--png", o.png});
  if (!o.json.empty()) outputs.push_back({"--json", o.json});
  topomap::io::require_distinct_paths({{"map", o.map}}, outputs);
  topomap::io::require_regular_file(o.map, "map");
  const mp::TopoMap map = mp::load_map(o.map);

  // Everything is rendered before the first file is written: a failed PNG render leaves no new PLY or SVG.
  mp::ExportStats ply_stats, svg_stats;
  const std::string ply = o.ply.empty() ? std::string() : mp::ply_document(map, poses, ply_stats);
  const std::string svg = o.svg.empty() && o.png.empty() ? std::string() : mp::svg_document(map, svg_stats);
  const std::string png = o.png.empty() ? std::string() : render_png(svg, o.png);
  const std::string json = o.json.empty() ? std::string() : mp::map_document(map);
  if (!o.ply.empty()) {
    topomap::io::write_file_atomically(o.ply, ply);
    report("PLY", o.ply, ply_stats);
  }
  if (!o.svg.empty()) {
    topomap::io::write_file_atomically(o.svg, svg);
    report("SVG", o.svg, svg_stats);
  }
  if (!o.png.empty()) {
    topomap::io::write_file_atomically(o.png, png);
    report("PNG", o.png, svg_stats);
  }
  if (!o.json.empty()) {
    topomap::io::write_file_atomically(o.json, json);
    std::cout << "JSON " << o.json << ": " << map.polytopes.size() << " polytopes, " << map.edges.size()
              << " edges, " << map.keyframes.size() << " keyframes (schema version " << mp::kJsonSchemaVersion
              << ")\n";
  }
  return 0;
}

const bool registered = topomap::tools::register_command(
    {"export",
     "write views of a map: --ply mesh (MeshLab/CloudCompare), --svg / --png top view, --json for planners",
     70, [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       sub.add_option("map", opt->map, "map file written by topomap build")->required();
       sub.add_option("--ply", opt->ply, "coloured polytope mesh plus trajectory (ASCII PLY)");
       sub.add_option("--svg", opt->svg, "top view: footprints and trajectory, before/after deformation");
       sub.add_option("--png", opt->png, "the top view rendered to PNG (needs rsvg-convert); no SVG is left");
       sub.add_option("--json", opt->json,
                      "the whole map (halfspaces, vertices, edges, poses) as JSON, optimised poses");
       sub.add_option("--poses", opt->poses,
                      "poses placing the PLY mesh: optimised (default, also optimized) or odometry")
           ->check(CLI::IsMember({"optimised", "optimized", "odometry"}));
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
