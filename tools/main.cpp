// The `topomap` program: one executable, one subcommand per file (see command_registry.hpp).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

#include "tools/command_registry.hpp"

namespace topomap::tools {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

bool register_command(Command command) {
  registry().push_back(std::move(command));
  return true;
}

const std::vector<Command>& registered_commands() {
  std::sort(registry().begin(), registry().end(), [](const Command& a, const Command& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  return registry();
}

}  // namespace topomap::tools

int main(int argc, char** argv) {
  using topomap::tools::registered_commands;
  CLI::App app{"topomap: deformable topological maps of free space, built directly on lidar point clouds"};
  // TOPOMAP_VERSION is the project's version (CMakeLists.txt, project(); tools/CMakeLists.txt).
  app.name("topomap");
  app.set_version_flag("--version", std::string("topomap ") + TOPOMAP_VERSION, "print the version and exit");
  app.require_subcommand(1, 1);
  std::function<int()> action;
  for (const auto& command : registered_commands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    // Every option's help line shows the value it has when not given ("--frames UINT=500"): the value of
    // its variable when the option is declared. Options without a meaningful value there (an output not
    // written unless asked, a default computed later) say their default in the description instead.
    sub->option_defaults()->always_capture_default();
    auto run = std::make_shared<std::function<int()>>();
    *run = command.setup(*sub);
    for (CLI::Option* option : sub->get_options())
      if (option->get_default_str() == "[]") option->default_str("");  // an empty list: nothing to show
    sub->callback([run, &action] { action = *run; });
  }
  if (argc <= 1) {
    // Nothing asked: what the program can do, rather than an error about a missing subcommand.
    std::cout << app.help();
    return 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return action ? action() : 2;
  } catch (const std::exception& e) {
    std::cerr << "topomap " << app.get_subcommands().front()->get_name() << ": error: " << e.what() << "\n";
    return 1;
  }
}
