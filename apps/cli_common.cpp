#include "cli_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <string_view>
#include <cstdint>
#include <map>

#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {

void MaterialOptions::add_to(CLI::App& cmd, unsigned fields) {
  if (fields & material_eps)
    cmd.add_option("--eps", m.eps, "normal restitution coefficient epsilon: n.g' = -eps n.g, in [0, 1]")
        ->capture_default_str();
  if (fields & material_mu)
    cmd.add_option("--mu", m.mu,
                   "Coulomb friction coefficient mu, in [0, inf]; 'inf' = constant tangential restitution beta0")
        ->capture_default_str();
  if (fields & material_beta0)
    cmd.add_option("--beta0", m.beta0,
                   "tangential restitution of sticking contacts, in (-1, 1]; near -1 smooth, +1 perfectly rough")
        ->capture_default_str();
  if (fields & material_beta_min)
    cmd.add_option("--beta-min", m.beta_min,
                   "floor on the tangential restitution (surface roughness, paper Sec. 4), in [-1, beta0]; "
                   "-1 = no floor")
        ->capture_default_str();
  if (fields & material_q)
    cmd.add_option("--q", m.q, "reduced moment of inertia q = 4I/(m a^2), in [1e-12, 2/3]; 0.4 = homogeneous spheres")
        ->capture_default_str();
}

Material MaterialOptions::get() const {
  validate(m);
  return m;
}

std::vector<CLI::Option*> TimeGridOptions::add_to(CLI::App& cmd) {
  return {cmd.add_option("--tau-min", tau_min, "first output time of the log-spaced grid, > 0")->capture_default_str(),
          cmd.add_option("--tau-max", tau_max, "last output time of the log-spaced grid, > tau-min")->capture_default_str(),
          cmd.add_option("--points", points, fmt::format("number of log-spaced output times, in [2, {}]", max_output_times))
              ->transform(count_in_range("points", 2, static_cast<double>(max_output_times)))
              ->capture_default_str()};
}

std::vector<double> TimeGridOptions::grid() const { return log_spaced(tau_min, tau_max, points); }

void OutputOptions::add_to(CLI::App& cmd, bool table) {
  cmd.add_flag("--json", json,
               table ? "write the table as one JSON object (parameters, method, version, columns, rows) instead of CSV "
                       "with '#' metadata lines"
                     : "print one JSON object on stdout (parameters, method, version and results)");
  cmd.add_option("-o,--out", out_file,
                 std::string(table ? "write the table" : "write the result (text, or JSON with --json)") +
                     " to FILE instead of stdout (atomically: temporary file and rename; through a symbolic link "
                     "its target; into a device or FIFO directly)");
}

void require_range(const std::string& name, double value, double lo, double hi, const std::string& allowed) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) throw InvalidParameter(name, allowed, value);
}

CLI::Validator count_in_range(const std::string& name, double lo, double hi) {
  const std::string range = hi == 1073741824.0 ? fmt::format("[{}, 2^30]", lo) : fmt::format("[{}, {:.0f}]", lo, hi);
  return CLI::Validator(
      [name, lo, hi, range](std::string& text) -> std::string {
        double x = 0;
        // " 5" is refused as the numbers of the other options are (strtod would skip the blank).
        const bool read = !text.empty() && !std::isspace(static_cast<unsigned char>(text.front())) &&
                          CLI::detail::lexical_cast(text, x);
        if (read && x >= lo && x <= hi && x == std::floor(x)) {
          text = std::to_string(static_cast<long long>(x));  // "1e3" -> "1000", which the integer option reads
          return {};
        }
        if (!read || !std::isfinite(x) || x != std::floor(x))
          return fmt::format("{} = {} is not an integer: allowed an integer in {}", name, text, range);
        return fmt::format("{} = {} is out of range: allowed an integer in {}", name, text, range);
      },
      "INT in " + range);
}

namespace {

// A whole number as strtod reads it ("0.5", "1e-3", "inf"), with nothing around it: "0.5 " or " 1" would
// otherwise reach the parser's own message, which does not say what is allowed.
bool is_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// A number a double cannot hold, which strtod would silently turn into 0 or inf: empty if the number is held.
std::string beyond_double_range(const std::string& text) {
  errno = 0;
  const double x = std::strtod(text.c_str(), nullptr);
  if (errno != ERANGE) return {};
  if (x == 0.0)
    return fmt::format("'{}' is too small for a double (nonzero values start at about 4.9e-324): write 0 if zero "
                       "is meant", text);
  if (std::isinf(x))
    return fmt::format("'{}' is too large for a double (at most about 1.8e308): write inf if infinity is meant", text);
  return {};  // a subnormal value: held, with fewer digits
}

}  // namespace

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t x = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, x);
        if (!text.empty() && r.ec == std::errc() && r.ptr == end) return {};
        // A power-of-ten form such as 1e3, as --N reads it, where the double holds the integer exactly (to 2^53).
        double d = 0;
        if (is_number(text) && CLI::detail::lexical_cast(text, d) && d >= 0 && d <= 9007199254740992.0 &&
            d == std::floor(d)) {
          text = std::to_string(static_cast<std::uint64_t>(d));
          return {};
        }
        // Quoted: " 3" or "3 " must show what was wrong with it.
        return fmt::format("'{}' is not an integer in [0, 2^64 - 1]", text);
      },
      "INT in [0, 2^64 - 1]");
}

void refuse_empty_values(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    refuse_empty_values(*sub);
    for (CLI::Option* opt : sub->get_options()) {
      if (opt->get_type_size_min() == 0) continue;
      // The option's own help states what it takes (and its range), so the refusal can say what to give.
      std::string wanted = opt->get_description().empty() ? "a value" : opt->get_description();
      // The allowed names or range its checks print in --help ("cvode-bdf|cvode-adams|...", "INT in [2, 2^30]").
      for (int i = 0;; ++i) {
        const CLI::Validator* v = nullptr;
        try {
          v = opt->get_validator(i);
        } catch (const CLI::OptionNotFound&) {
          break;
        }
        if (const std::string d = v->get_description(); !d.empty()) wanted += " (" + d + ")";
      }
      const bool number = opt->get_type_name() == "FLOAT";
      opt->transform(CLI::Validator(  // a transform runs before the other checks
          [wanted, number](std::string& text) -> std::string {
            if (text.empty()) return "an empty value is not allowed (it is not zero); expected: " + wanted;
            if (number && !is_number(text)) return "'" + text + "' is not a number; expected: " + wanted;
            if (number)
              if (std::string e = beyond_double_range(text); !e.empty()) return e + "; expected: " + wanted;
            return std::string();
          },
          ""));
    }
  }
}

void refuse_malformed_arguments(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2) return;
  const CLI::App* command = nullptr;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == argv[1]) command = sub;
  if (command == nullptr) return;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    // "-o=F" would take "=F" as the value (a file named "=F"): the short form is "-o F".
    if (arg.size() > 2 && arg[0] == '-' && arg[1] != '-' && arg[2] == '=' &&
        command->get_option_no_throw(arg.substr(0, 2)) != nullptr)
      throw InputError(fmt::format("{}: write '{} VALUE' or the long form '--name=VALUE'; '{}' would take '{}' as the "
                                   "value",
                                   arg.substr(0, 2), arg.substr(0, 2), arg, arg.substr(2)));
    if (arg.rfind("--", 0) != 0) continue;
    const std::size_t eq = arg.find('=');
    const std::string flag = arg.substr(0, eq);
    const CLI::Option* opt = command->get_option_no_throw(flag);
    if (opt != nullptr && opt->get_type_size_min() > 0 && eq != std::string::npos && eq + 1 == arg.size())
      throw InputError(fmt::format("{}: an empty value is not allowed (it is not zero); expected: {}", flag,
                                   opt->get_description()));
    if (opt == nullptr || opt->get_delimiter() == '\0') continue;
    const char d = opt->get_delimiter();
    const std::string value = eq != std::string::npos ? arg.substr(eq + 1) : (i + 1 < argc ? argv[i + 1] : "");
    if (value.empty()) continue;  // an empty value is refused by the option itself
    const bool empty_item = value.front() == d || value.back() == d || value.find(std::string(2, d)) != std::string::npos;
    if (empty_item)
      throw InputError(fmt::format("{}: an empty item in the list '{}' is not allowed (it is not zero); expected: {}",
                                   flag, value, opt->get_description()));
  }
}

namespace {

// "-0", "-0.0", "-.0e5": a zero written with a sign.
bool negative_zero(std::string_view t) {
  static const std::regex zero(R"(-(0+\.?0*|\.0+)([eE][+-]?[0-9]+)?)");
  return std::regex_match(t.begin(), t.end(), zero);
}

}  // namespace

void normalize_negative_zero(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::size_t eq = arg.rfind("--", 0) == 0 ? arg.find('=') : std::string::npos;
    const std::size_t from = eq == std::string::npos ? 0 : eq + 1;
    std::string out = arg.substr(0, from);
    std::size_t start = from;
    while (true) {  // every comma-separated item
      const std::size_t end = std::min(arg.find(',', start), arg.size());
      const std::string_view item(arg.data() + start, end - start);
      out += negative_zero(item) ? std::string_view("0") : item;
      if (end == arg.size()) break;
      out += ',';
      start = end + 1;
    }
    if (out.size() < arg.size()) std::memcpy(argv[i], out.c_str(), out.size() + 1);  // only ever shorter
  }
}

namespace {

// The flag that sets the library parameter `name` in `command`, or "" where it has none.
std::string flag_of(const std::string& name, const CLI::App& command) {
  // Library names that are not the flag's name with '_' written as '-'.
  static const std::map<std::string, std::vector<std::string>> renamed{
      {"t_c", {"tc"}}, {"fixed_step", {"rk4-step"}}, {"histogram_bins", {"bins"}}, {"cohesion", {"cohesion", "kappa"}}, {"r0", {"R0"}}};
  const auto it = renamed.find(name);
  for (std::string flag : it != renamed.end() ? it->second : std::vector<std::string>{name}) {
    std::replace(flag.begin(), flag.end(), '_', '-');
    flag = "--" + flag;
    for (const CLI::Option* opt : command.get_options())
      if (opt->check_name(flag)) return flag;
  }
  return {};
}

}  // namespace

std::string message_with_flag(const InvalidParameter& e, const CLI::App* command) {
  std::string what = e.what();
  if (command == nullptr) return what;
  const std::string flag = flag_of(e.name(), *command);
  if (flag.empty()) return what;
  // A bound named after another parameter ("(tau_min, inf)") is written as that parameter's flag too.
  const std::size_t allowed_at = what.rfind(e.allowed());
  if (allowed_at != std::string::npos) {
    std::string allowed, word;
    const auto flush = [&] {
      const std::string other = word.find('_') != std::string::npos ? flag_of(word, *command) : std::string();
      allowed += other.empty() ? word : other;
      word.clear();
    };
    for (const char ch : e.allowed()) {
      if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') {
        word += ch;
      } else {
        flush();
        allowed += ch;
      }
    }
    flush();
    what.replace(allowed_at, e.allowed().size(), allowed);
  }
  // The value is named as the flag spells it ("--tau-max: tau-max = ..." rather than the library's tau_max, "--R0: R0"
  // rather than r0).
  const std::string named = e.name() + " = ";
  if (what.starts_with(named)) what.replace(0, e.name().size(), flag.substr(2));
  // The form of CLI11's own errors: "--flag: message".
  return flag + ": " + what;
}

InvalidParameter as_tau_max_refusal(const InvalidParameter& e, double tau_max) {
  std::string allowed = e.allowed();
  if (allowed.starts_with("[0, ")) allowed.replace(0, 4, "(tau_min, ");
  return InvalidParameter("tau-max", allowed, tau_max);
}

void announce_long_work(std::string_view command, const std::string& what, double seconds) {
  if (!(seconds > 60.0) || !std::isfinite(seconds)) return;
  const std::string duration = seconds < 3600.0    ? fmt::format("{:.0f} min", seconds / 60.0)
                               : seconds < 172800.0 ? fmt::format("{:.1f} h", seconds / 3600.0)
                                                    : fmt::format("{:.0f} days", seconds / 86400.0);
  std::fprintf(stderr, "%s: %s: some %s\n", std::string(command).c_str(), what.c_str(), duration.c_str());
  std::fflush(stderr);
}

}  // namespace roughcool::app
