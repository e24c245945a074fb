#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself here at static-initialisation time,
// so adding a subcommand touches only its own file and apps/CMakeLists.txt.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace roughcool::app {

/// Adds a subcommand to `parent` and sets its callback. The callback may throw InvalidParameter (exit 2).
using CommandSetup = std::function<void(CLI::App& parent)>;

struct CommandEntry {
  std::string name;
  CommandSetup setup;
};

std::vector<CommandEntry>& command_registry();

struct RegisterCommand {
  RegisterCommand(std::string name, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(setup)});
  }
};

}  // namespace roughcool::app
