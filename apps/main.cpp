// roughcool: one executable, one subcommand per task. Parsing happens here, at the edge; the libraries
// receive validated structs. Bad input is one line on stderr and exit code 2.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string_view>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "roughcool/sim/protocol.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/version.hpp"
#include "sweep_mpi.hpp"

namespace roughcool::app {
std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

namespace {

std::string command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const auto* sub : app.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); }))
    names.push_back(sub->get_name());
  std::sort(names.begin(), names.end());
  return fmt::format("{}", fmt::join(names, ", "));
}

/// The first word that is not an option must name a subcommand; CLI11 would say "A subcommand is required".
void require_known_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return;
  const std::string_view word = argv[1];
  if (!word.empty() && word.front() == '-') return;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == word) return;
  throw InputError(fmt::format("unknown command '{}': the commands are {}", word, command_names(app)));
}

/// CLI11's own messages ("A subcommand is required", "The following arguments were not expected: 1 --bogus",
/// "snapshots is required", "--eps: 1 required FLOAT missing") in the words of the other input errors: what is wrong,
/// for which command, and where its options are listed.
std::string parse_error_message(const CLI::ParseError& e, const CLI::App& app) {
  const CLI::App* command = nullptr;
  for (const auto* sub : app.get_subcommands()) command = sub;
  const std::string what = e.what();
  const std::string name = command ? command->get_name() : std::string();
  const std::string help = command ? fmt::format("roughcool {} --help", name) : std::string("roughcool --help");
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    if (!command) return fmt::format("no command given: the commands are {} ({} says what each does)", command_names(app), help);
    for (const CLI::Option* opt : command->get_options())
      if (opt->get_positional() && what == opt->get_name() + " is required")
        return fmt::format("{}: no {} given: {} expected ({})", name, opt->get_name(), opt->get_description(), help);
    return fmt::format("{}: {} ({})", name, what, help);
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    std::vector<std::string> words;
    std::string word;
    for (const char c : what.substr(what.find(": ") == std::string::npos ? what.size() : what.find(": ") + 2))
      if (c == ' ') {
        if (!word.empty()) words.push_back(word);
        word.clear();
      } else {
        word += c;
      }
    if (!word.empty()) words.push_back(word);
    const auto option = std::find_if(words.begin(), words.end(), [](const std::string& w) { return w.front() == '-'; });
    const std::string where = command ? fmt::format("for {}", name) : std::string("before the command");
    if (option != words.end()) return fmt::format("unknown option '{}' {} (its options: {})", *option, where, help);
    if (!words.empty())
      return fmt::format("unexpected argument '{}' {}: {} takes options only ({})", words.front(), where,
                         command ? name : std::string("roughcool"), help);
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    const std::string flag = what.substr(0, what.find(':'));
    if (what.find("At Most") != std::string::npos)
      return fmt::format("{}: given more than once; give it once ({})", flag, help);
    if (what.find("missing") != std::string::npos) return fmt::format("{}: a value is missing after it ({})", flag, help);
  }
  return what;
}

/// Bad input (exit 2): one line on stderr. Under an MPI launcher every process checks the same input, so only
/// rank 0 says it.
int bad_input(const std::string& message) {
  // One write: under mpirun the launcher's own banner could otherwise land between the prefix and the message.
  if (launched_rank() == 0) std::cerr << ("roughcool: error: " + message + "\n") << std::flush;
  return 2;
}

}  // namespace
}  // namespace roughcool::app

int main(int argc, char** argv) {
  using namespace roughcool;
  CLI::App app{"roughcool: kinetic theory and simulation of freely cooling granular gases of rough spheres with "
               "Coulomb friction (Herbst, Huthmann & Zippelius, Granular Matter 2000)"};
  app.set_version_flag("--version", roughcool::version);
  app.require_subcommand(1);
  for (auto& entry : app::command_registry()) entry.setup(app);
  app::refuse_empty_values(app);
  const CLI::App* command = nullptr;
  try {
    app::require_known_command(app, argc, argv);
    app::refuse_malformed_arguments(app, argc, argv);
    app::normalize_negative_zero(argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return app::bad_input(app::parse_error_message(e, app));
  } catch (const InvalidParameter& e) {
    for (const auto* sub : app.get_subcommands()) command = sub;
    return app::bad_input(app::message_with_flag(e, command));
  } catch (const sim::DirectoryInUse& e) {
    // The library says what the directory holds; the options that deal with it are the program's (dsmc has no
    // --resume).
    for (const auto* sub : app.get_subcommands()) command = sub;
    const bool resume = e.resumable() && command != nullptr && command->get_option_no_throw("--resume") != nullptr;
    std::string what = e.what();
    if (const auto at = what.find("resume that run, "); !resume && at != std::string::npos) what.erase(at, 17);
    return app::bad_input(fmt::format("{} ({}--force, or another --out)", what, resume ? "--resume, " : ""));
  } catch (const InputError& e) {
    return app::bad_input(e.what());
  } catch (const std::exception& e) {
    std::cerr << "roughcool: error: " << e.what() << "\n";
    return 1;
  }
  // Results printed to a full disk or a closed descriptor must not end in exit 0.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "roughcool: error: cannot write to standard output\n";
    return 2;
  }
  return 0;
}
