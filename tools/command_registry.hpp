#pragma once
/// \file
/// Subcommands of the `topomap` program register themselves here, one file per subcommand
/// (tools/cmd_*.cpp), so that adding a subcommand touches no other file.

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace topomap::tools {

/// What a subcommand file provides: its name, its place in the help listing, and a function that
/// declares its options on `sub` and returns the action to run once parsing succeeded.
/// The action returns the process exit code.
struct Command {
  std::string name;
  std::string summary;
  int order = 100;  ///< position in `topomap --help`, smaller first
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

/// Adds a subcommand; called from a static initialiser in each cmd_*.cpp.
bool register_command(Command command);

/// All registered subcommands, sorted by `order` then name.
const std::vector<Command>& registered_commands();

}  // namespace topomap::tools
