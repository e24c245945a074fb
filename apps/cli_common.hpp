#pragma once
// Options shared by the subcommands, parsed once here into typed, validated structs.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/material.hpp"

namespace roughcool::app {

/// --eps --mu --beta0 --beta-min --q. mu accepts "inf".
struct MaterialOptions {
  Material m;
  void add_to(CLI::App& cmd);
  /// Validated material (throws InvalidParameter).
  Material get() const;
};

/// --json and -o/--out FILE (with `table`): where the result goes and in which form.
struct OutputOptions {
  bool json = false;      ///< --json: one JSON object instead of CSV (or text)
  std::string out_file;   ///< -o/--out FILE: write there instead of stdout
  void add_to(CLI::App& cmd, bool table = true);
};

/// Checks a double is finite (NaN and inf are rejected) and inside [lo, hi]; throws InvalidParameter otherwise.
void require_range(const std::string& name, double value, double lo, double hi, const std::string& allowed);
/// Validator for a count option: an integer in [lo, 2^30], checked on the text, so that "-5" is refused instead of
/// wrapping around to 2^64 - 5 in a std::size_t; "1e3" is accepted as 1000. Message: "NAME = TEXT is out of
/// range: allowed ...".
CLI::Validator count_in_range(const std::string& name, double lo, double hi = 1073741824.0);
/// Validator for a seed: a decimal integer in [0, 2^64 - 1], exactly ("-1" would otherwise wrap to 2^64 - 1).
CLI::Validator seed_value(const std::string& name);
/// Strictly increasing, finite list.
void require_increasing(const std::string& name, const std::vector<double>& values);
/// Every option that takes a value refuses an empty one ("--eps ''" would otherwise read as 0, "-o ''" as stdout).
/// Call once after all subcommands are set up.
void refuse_empty_values(CLI::App& app);
/// The library's InvalidParameter message after the flag of `command` that sets the parameter, as CLI11 writes its
/// own errors ("--bins: histogram_bins = 0 is out of range ..."); unchanged where the command has no such flag.
std::string message_with_flag(const InvalidParameter& e, const CLI::App* command);
/// Creates `dir` if needed and checks that a file can be written there; InputError otherwise.
void prepare_output_directory(const std::string& dir);

}  // namespace roughcool::app
