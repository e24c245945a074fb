#pragma once
// Options shared by the subcommands, parsed once here into typed, validated structs.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>
#include <vector>

#include "roughcool/theory/enum_names.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/material.hpp"

namespace roughcool::app {

/// Which material options a command has (a command that sweeps one of them, or does not use it, leaves it out).
enum MaterialField : unsigned {
  material_eps = 1,
  material_mu = 2,
  material_beta0 = 4,
  material_beta_min = 8,
  material_q = 16,
  material_all = 31,
};

/// --eps --mu --beta0 --beta-min --q, one help text each for every command. mu accepts "inf".
struct MaterialOptions {
  Material m;
  void add_to(CLI::App& cmd, unsigned fields = material_all);
  /// Validated material (throws InvalidParameter).
  Material get() const;
};

/// --tau-min --tau-max --points: log-spaced output times, the same three options in every command that has them.
struct TimeGridOptions {
  double tau_min = 1e-3, tau_max = 1e6;
  int points = 61;
  /// The three options, for a command that offers another way of giving the times (excludes).
  std::vector<CLI::Option*> add_to(CLI::App& cmd);
  /// log_spaced(tau_min, tau_max, points); InvalidParameter from the library when they do not make a grid.
  std::vector<double> grid() const;
};

/// --json and -o/--out FILE: where the result (a table, or text) goes and in which form.
struct OutputOptions {
  bool json = false;      ///< --json: one JSON object instead of CSV (or text)
  std::string out_file;   ///< -o/--out FILE: write there instead of stdout
  void add_to(CLI::App& cmd, bool table = true);
};

/// Checks a double is finite (NaN and inf are rejected) and inside [lo, hi]; throws InvalidParameter otherwise.
void require_range(const std::string& name, double value, double lo, double hi, const std::string& allowed);
/// The library's refusal of an output time ("tau", range from 0) as that of the grid's last time --tau-max (range
/// from --tau-min): on a log-spaced grid it is tau-max that must come down.
InvalidParameter as_tau_max_refusal(const InvalidParameter& e, double tau_max);
/// Validator for a count option: an integer in [lo, 2^30], checked on the text, so that "-5" is refused instead of
/// wrapping around to 2^64 - 5 in a std::size_t; "1e3" is accepted as 1000. Message: "NAME = TEXT is out of
/// range: allowed ...".
CLI::Validator count_in_range(const std::string& name, double lo, double hi = 1073741824.0);
/// Validator (a transform) for a seed: a decimal integer in [0, 2^64 - 1], exactly ("-1" would otherwise wrap to
/// 2^64 - 1), or a power-of-ten form such as 1e3 that a double holds exactly (up to 2^53), as counts are read.
CLI::Validator seed_value();
/// The one check of every enum option: a name of the enum's table passes; anything else is
/// "NAME = TEXT is out of range: allowed a, b or c" (NAME: the flag without its dashes).
template <NamedEnum E>
CLI::Validator enum_value(const std::string& name) {
  std::string names;
  for (const auto n : enum_names<E>()) names += (names.empty() ? "" : "|") + std::string(n);
  return CLI::Validator(
      [name](std::string& text) -> std::string {
        return parse_enum<E>(text) ? std::string() : InvalidParameter(name, enum_choices<E>(), text).what();
      },
      names);
}
/// An option FLAG whose value is one of the names of E; the help shows the names and the default by name.
template <NamedEnum E>
CLI::Option* add_enum_option(CLI::App& cmd, const std::string& flag, E& value, const std::string& help) {
  const auto assign = [&value](const CLI::results_t& text) {
    const auto parsed = parse_enum<E>(text.back());
    if (parsed) value = *parsed;
    return parsed.has_value();
  };
  return cmd.add_option(flag, assign, help)
      ->type_name("NAME")
      ->check(enum_value<E>(flag.substr(flag.find_first_not_of('-'))))
      ->default_str(std::string(enum_name(value)));
}
/// Every option that takes a value refuses an empty one ("--eps ''" would otherwise read as 0, "-o ''" as stdout).
/// Call once after all subcommands are set up.
void refuse_empty_values(CLI::App& app);

/// Refuses, on the raw arguments before parsing, what the parser would read silently as something else: an empty
/// item in a comma-separated list ("0.1,,0.2" or a trailing comma, dropped), "--flag=" (an empty value) and "-o=F"
/// (the value "=F"); throws InputError naming the option.
void refuse_malformed_arguments(const CLI::App& app, int argc, const char* const* argv);
/// Rewrites every value written as a zero with a sign ("-0", "-0.0", an item of a list) as "0", in place, before
/// parsing: -0 is 0, and its sign would otherwise reach the theory (1/mu = -inf) and the provenance.
void normalize_negative_zero(int argc, char** argv);
/// The library's InvalidParameter message after the flag of `command` that sets the parameter, as CLI11 writes its
/// own errors ("--bins: histogram_bins = 0 is out of range ..."); unchanged where the command has no such flag.
std::string message_with_flag(const InvalidParameter& e, const CLI::App* command);

/// Collisions per second of one core as measured (docs/bench/sim.md, docs/bench/dsmc.md): the fall with N is memory
/// latency. What the cost announced before a run assumes.
inline double single_core_collision_rate(bool dsmc, std::size_t N) {
  return dsmc ? (N <= 100000 ? 4e6 : 1e6) : (N <= 100000 ? 1e6 : 3e5);
}
/// Rate of the raw-rule Monte Carlo of rates and derive on one core (1e7 pairs in about 2 s).
inline constexpr double montecarlo_pairs_per_second = 5e6;
/// Before work expected to take more than a minute, one line on stderr, "COMMAND: WHAT: some 3 min", so that a long
/// job is no surprise; nothing for shorter work.
void announce_long_work(std::string_view command, const std::string& what, double seconds);

}  // namespace roughcool::app
