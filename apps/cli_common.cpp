#include "cli_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "roughcool/theory/error.hpp"

namespace roughcool::app {

void MaterialOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--eps", m.eps, "normal restitution coefficient epsilon: n.g' = -eps n.g, in [0, 1]")
      ->capture_default_str();
  cmd.add_option("--mu", m.mu,
                 "Coulomb friction coefficient mu, in [0, inf]; 'inf' = constant tangential restitution beta0")
      ->capture_default_str();
  cmd.add_option("--beta0", m.beta0,
                 "tangential restitution of sticking contacts, in (-1, 1]; -1 smooth, +1 perfectly rough")
      ->capture_default_str();
  cmd.add_option("--beta-min", m.beta_min,
                 "floor on the tangential restitution (surface roughness, paper Sec. 4), in [-1, beta0]; "
                 "-1 = no floor")
      ->capture_default_str();
  cmd.add_option("--q", m.q, "reduced moment of inertia q = 4I/(m a^2), in (0, 2/3]; 0.4 = homogeneous spheres")
      ->capture_default_str();
}

Material MaterialOptions::get() const {
  validate(m);
  return m;
}

void OutputOptions::add_to(CLI::App& cmd, bool table) {
  cmd.add_flag("--json", json,
               table ? "write the table as one JSON object (parameters, method, version, columns, rows) instead of CSV "
                       "with '#' metadata lines"
                     : "print one JSON object on stdout (parameters, method, version and results)");
  if (table) {
    cmd.add_option("-o,--out", out_file,
                   "write the table to FILE instead of stdout (atomically: temporary file and rename; through a "
                   "symbolic link its target; into a device or FIFO directly)");
  }
}

void require_range(const std::string& name, double value, double lo, double hi, const std::string& allowed) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) throw InvalidParameter(name, allowed, value);
}

CLI::Validator count_in_range(const std::string& name, double lo, double hi) {
  const std::string range = hi == 1073741824.0 ? fmt::format("[{}, 2^30]", lo) : fmt::format("[{}, {:g}]", lo, hi);
  return CLI::Validator(
      [name, lo, hi, range](std::string& text) -> std::string {
        double x = 0;
        if (CLI::detail::lexical_cast(text, x) && x >= lo && x <= hi && x == std::floor(x)) {
          text = std::to_string(static_cast<long long>(x));  // "1e3" -> "1000", which the integer option reads
          return {};
        }
        return fmt::format("{} = {} is out of range: allowed an integer in {}", name, text, range);
      },
      "INT in " + range);
}

CLI::Validator seed_value(const std::string& name) {
  return CLI::Validator(
      [name](std::string& text) -> std::string {
        std::uint64_t x = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, x);
        if (!text.empty() && r.ec == std::errc() && r.ptr == end) return {};
        return fmt::format("{} = {} is out of range: allowed an integer in [0, 2^64 - 1]", name, text);
      },
      "INT in [0, 2^64 - 1]");
}

void require_increasing(const std::string& name, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) throw InvalidParameter(name, "finite, strictly increasing values", values[i]);
    if (i > 0 && !(values[i] > values[i - 1]))
      throw InvalidParameter(name, "strictly increasing values", values[i]);
  }
}

void refuse_empty_values(CLI::App& app) {
  const CLI::Validator not_empty(
      [](std::string& text) -> std::string {
        return text.empty() ? "an empty value is not allowed (it is not zero): give a value" : std::string();
      },
      "");
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    refuse_empty_values(*sub);
    for (CLI::Option* opt : sub->get_options())
      if (opt->get_type_size_min() > 0) opt->transform(not_empty);  // a transform runs before the other checks
  }
}

std::string message_with_flag(const InvalidParameter& e, const CLI::App* command) {
  const std::string what = e.what();
  if (command == nullptr) return what;
  // Library names that are not the flag's name with '_' written as '-'.
  static const std::map<std::string, std::string> renamed{
      {"t_c", "tc"}, {"fixed_step", "rk4-step"}, {"histogram_bins", "bins"}};
  const auto it = renamed.find(e.name());
  std::string flag = it != renamed.end() ? it->second : e.name();
  std::replace(flag.begin(), flag.end(), '_', '-');
  flag = "--" + flag;
  bool has_flag = false;
  for (const CLI::Option* opt : command->get_options())
    if (opt->check_name(flag)) has_flag = true;
  // The form of CLI11's own errors: "--flag: message".
  return has_flag ? flag + ": " + what : what;
}

void prepare_output_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(fmt::format("cannot create output directory '{}'", dir));
  const std::string probe = (std::filesystem::path(dir) / ".roughcool-write-test.tmp").string();
  {
    std::ofstream out(probe);
    if (!(out << "x")) throw InputError(fmt::format("output directory '{}' is not writable", dir));
  }
  std::remove(probe.c_str());
}

}  // namespace roughcool::app
