// roughcool analyze: what existing snapshots say about the homogeneous cooling state (docs/analyze.md).
#include <fmt/format.h>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/compare/analyze.hpp"
#include "roughcool/sim/snapshot.hpp"

namespace roughcool::app {
namespace {

struct AnalyzeArgs : CommandArgs {
  std::vector<std::string> files;
  compare::AnalyzeOptions options;
  OutputOptions output;
};

struct AnalyzeResult {
  nlohmann::ordered_json analysis;
  Provenance meta;
};

AnalyzeResult run_analyze(const AnalyzeArgs& a) {
  // The grid is checked before any file is read: a bad option costs no reading of large files.
  require_range("grid", a.options.grid, compare::min_analyze_grid, compare::max_analyze_grid,
                fmt::format("an integer in [{}, {}]", compare::min_analyze_grid, compare::max_analyze_grid));
  std::vector<sim::Snapshot> snaps;
  for (const auto& f : a.files) snaps.push_back(sim::read_snapshot(f));
  const compare::Analysis an = compare::analyze_snapshots(snaps, a.files, a.options);
  Provenance meta = Provenance::for_command("analyze");
  meta.set("snapshots", a.files.size()).set("grid", a.options.grid);
  meta.set("method", "moments, KS tests and census of the spins; cell averages and Fourier modes at 2 pi/L "
                     "(docs/analyze.md)");
  return {compare::analysis_json(an), meta};
}

// One line per quantity: "section.name = value", with " +- se" when there is a standard error.
void render(const nlohmann::ordered_json& j, const std::string& prefix, std::string& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (key.size() > 3 && key.compare(key.size() - 3, 3, "_se") == 0 && j.contains(key.substr(0, key.size() - 3)))
      continue;
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (it->is_object()) {
      render(*it, name, out);
      continue;
    }
    std::string value = it->is_string() ? it->get<std::string>() : it->dump();
    if (it->is_number_float()) value = fmt::format("{:.6g}", it->get<double>());
    if (it->is_null()) value = "undefined";
    out += name + " = " + value;
    if (j.contains(key + "_se") && j[key + "_se"].is_number())
      out += fmt::format(" +- {:.2g}", j[key + "_se"].get<double>());
    out += "\n";
  }
}

void write_analyze(const AnalyzeResult& r, const AnalyzeArgs& a) {
  if (a.output.json) {
    print_json(r.meta, r.analysis);
    return;
  }
  std::string text = fmt::format("# roughcool analyze: {} snapshot(s)\n", a.files.size());
  nlohmann::ordered_json body = r.analysis;
  for (const auto& f : body["snapshots"]) text += fmt::format("# {} (tau = {})\n", f["file"].get<std::string>(), f["tau"].dump());
  body.erase("snapshots");
  render(body, "", text);
  text += r.meta.lines("# ");
  write_stdout(text);
}

void add_analyze_options(CLI::App& c, AnalyzeArgs& a) {
  c.add_option("snapshots", a.files, "snapshot files (HDF5, or the binary format of earlier versions)")
      ->required()
      ->type_name("SNAPSHOT...");
  c.add_option("--grid", a.options.grid,
               fmt::format("cells per side of the grid of the spatial analysis, an integer in [{}, {}]",
                           compare::min_analyze_grid, compare::max_analyze_grid))
      ->transform(count_in_range("grid", compare::min_analyze_grid, compare::max_analyze_grid))
      ->capture_default_str();
  a.output.add_to(c, false);
}

const RegisterCommand reg = command<AnalyzeArgs, AnalyzeResult>(
    "analyze",
    "Analyse snapshots of sim or dsmc: velocity statistics (kurtosis, Sonine a20, a02, a11, <P2(v.omega)>), "
    "KS tests of ln|omega| against a log-normal and a Maxwellian of the same median, the fast-spinner census and "
    "how long the top spinners stay the same spheres; with positions (sim) the spatial structure: flow energy on "
    "a grid, velocity and density modes at the smallest wave vectors, cell density variance, local temperature, "
    "and whether the gas is homogeneous. Several snapshots: means with standard errors (<name>_se).",
    add_analyze_options, run_analyze, write_analyze);

}  // namespace
}  // namespace roughcool::app
