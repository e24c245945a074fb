#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself here at static-initialisation time,
// so adding a subcommand touches only its own file and apps/CMakeLists.txt.
//
// Every subcommand has one shape:
//   struct XArgs : CommandArgs { ...option groups and options... };
//   XResult run_x(const XArgs&);                  // the computation: no I/O, throws InvalidParameter on bad input
//   void write_x(const XResult&, const XArgs&);   // the result to stdout or files
//   const RegisterCommand reg = command<XArgs>("x", "description", add_x_options, run_x, write_x);
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <set>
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

/// The base of every Args struct: which options the user gave (an explicit value that overrides a scene, an
/// option that belongs to another mode).
struct CommandArgs {
  std::set<std::string> given;  ///< long names with their dashes, e.g. "--eps"
  bool was_given(const std::string& flag) const { return given.count(flag) > 0; }
};

/// Registers a subcommand of the one shape above.
template <class Args, class Result>
RegisterCommand command(std::string name, std::string description, void (*add_options)(CLI::App&, Args&),
                        Result (*run)(const Args&), void (*write)(const Result&, const Args&)) {
  return RegisterCommand(name, [=](CLI::App& parent) {
    auto args = std::make_shared<Args>();
    CLI::App* cmd = parent.add_subcommand(name, description);
    add_options(*cmd, *args);
    cmd->callback([=] {
      for (const CLI::Option* opt : cmd->get_options())
        if (opt->count() > 0) args->given.insert(opt->get_name());
      write(run(*args), *args);
    });
  });
}

}  // namespace roughcool::app
