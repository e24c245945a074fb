// roughcool analyze: what existing snapshots say about the homogeneous cooling state (docs/analyze.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "plot_output.hpp"
#include "roughcool/compare/analyze.hpp"
#include "roughcool/sim/snapshot.hpp"

namespace roughcool::app {
namespace {

struct AnalyzeArgs : CommandArgs {
  std::vector<std::string> files;
  compare::AnalyzeOptions options;
  OutputOptions output;
  PlotOptions plot;
};

/// Bins of the ln|omega| histogram of --plot.
constexpr int plot_bins = 60;

struct AnalyzeResult {
  nlohmann::ordered_json analysis;
  Provenance meta;
  std::optional<compare::Plot> plot;  ///< with --plot
};

// The ln|omega| histogram of the snapshots (--plot): spheres per bin on a log axis, so that the few fast spinners
// in the tail stay visible; beside it the fitted log-normal and the Maxwellian of the same median, both as
// expected counts, and the fast-spinner threshold. With several snapshots each is taken relative to its own median
// (their scales differ when their tau do), the log-normal fitted to the pooled values.
compare::Plot spin_plot(const std::vector<sim::Snapshot>& snaps, const Provenance& meta) {
  using namespace compare;
  const bool several = snaps.size() > 1;
  std::vector<double> x;  // ln|omega|, or ln(|omega|/median) of its snapshot
  double median_single = 0;
  for (const auto& s : snaps) {
    std::vector<double> norms(s.N);
    for (std::size_t i = 0; i < s.N; ++i)
      norms[i] = std::hypot(s.w_phys(i, 0), s.w_phys(i, 1), s.w_phys(i, 2));
    std::vector<double> sorted = norms;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
    median_single = median;
    for (const double n : norms)
      if (n > 0 && (!several || median > 0)) x.push_back(std::log(several ? n / median : n));
  }
  const std::string x_label = several ? "ln(|omega| / median |omega| of its snapshot)" : "ln |omega|";
  Plot p;
  p.provenance = meta;
  p.provenance.set("histogram_bins", plot_bins);
  PlotData hist{{"ln_abs_omega", "count", "lognormal_expected", "maxwellian_expected"}, {}};
  double mean = 0, var = 0;
  for (const double v : x) mean += v;
  if (!x.empty()) mean /= double(x.size());
  for (const double v : x) var += (v - mean) * (v - mean);
  const double sd = x.size() > 1 ? std::sqrt(var / double(x.size())) : 0.0;
  // Maxwellian of |omega| with the sample's median: sigma = median / sqrt(median of chi^2_3) (= 2.365974).
  const double median = several ? 1.0 : median_single;
  const double sigma = median / std::sqrt(2.3659738843753377);
  double top = 1;
  if (!x.empty()) {
    const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
    const double lo = *lo_it, hi = *hi_it > *lo_it ? *hi_it : *lo_it + 1.0;
    const int bins = plot_bins;
    const double width = (hi - lo) / bins;
    std::vector<double> count(static_cast<std::size_t>(bins), 0.0);
    for (const double v : x) count[static_cast<std::size_t>(std::min(bins - 1, int((v - lo) / width)))] += 1.0;
    const double n = double(x.size());
    for (int b = 0; b < bins; ++b) {
      const double c = lo + (b + 0.5) * width, u = std::exp(c);
      const double z = sd > 0 ? (c - mean) / sd : 0.0;
      const double lognormal = sd > 0 ? n * width * std::exp(-0.5 * z * z) / (std::sqrt(2 * std::numbers::pi) * sd) : 0.0;
      const double maxwell = sigma > 0 ? n * width * std::sqrt(2.0 / std::numbers::pi) * std::pow(u / sigma, 3) *
                                             std::exp(-0.5 * (u / sigma) * (u / sigma))
                                       : 0.0;
      hist.rows.push_back({c, count[static_cast<std::size_t>(b)], lognormal, maxwell});
      top = std::max(top, count[static_cast<std::size_t>(b)]);
    }
  }
  const double threshold = std::log(compare::fast_spinner_factor * median);
  p.title = fmt::format("ln|omega| of {} snapshot(s), {} spinning spheres: counts on a log axis", snaps.size(), x.size());
  p.data = {hist, {{"ln_abs_omega", "count"}, {{threshold, 0.5}, {threshold, 2 * top}}}};
  Panel h{fmt::format("log-normal fit: mean {:.3g}, sd {:.3g}; Maxwellian of the same median", mean, sd), x_label,
          "spheres per bin", AxisScale::linear, AxisScale::log};
  h.key = "top left";
  h.y_min = 0.5;
  h.y_max = 2 * top;
  h.curves = {{0, 1, 2, 0, CurveStyle::steps, "snapshot(s)", 1},
              {0, 1, 3, 0, CurveStyle::lines, "log-normal fit", 3, 2},
              {0, 1, 4, 0, CurveStyle::lines, "Maxwellian, same median", 2},
              {1, 1, 2, 0, CurveStyle::lines, fmt::format("fast spinners: > {:g} x median", compare::fast_spinner_factor), 7, 3, 1}};
  p.panels = {h};
  return p;
}


// The value of `key` in a snapshot's provenance ("key: value" lines); empty when it has none.
std::string provenance_value(const std::string& provenance, const std::string& key) {
  std::size_t pos = 0;
  while (pos < provenance.size()) {
    std::size_t end = provenance.find('\n', pos);
    if (end == std::string::npos) end = provenance.size();
    const std::string_view line(provenance.data() + pos, end - pos);
    if (line.size() > key.size() + 1 && line.substr(0, key.size()) == key && line[key.size()] == ':')
      return std::string(line.substr(key.size() + 2 <= line.size() ? key.size() + 2 : key.size() + 1));
    pos = end + 1;
  }
  return {};
}

// What the analysed snapshots were run with, from their provenance: the material and the command of the first,
// and the seed and stream of each (one value when all share it).
void set_snapshot_provenance(Provenance& meta, const std::vector<sim::Snapshot>& snaps) {
  const std::string& p = snaps.front().provenance;
  for (const char* key : {"command", "eps", "mu", "beta0", "beta_min", "q", "cohesion_kappa"}) {
    const std::string v = provenance_value(p, key);
    if (v.empty()) continue;
    const std::string name = std::string(key) == "command" ? "source_command" : key;
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end && *end == '\0' && end != v.c_str())
      meta.set(name, x);
    else
      meta.set(name, v);
  }
  std::vector<std::uint64_t> seeds, streams;
  for (const auto& s : snaps) {
    seeds.push_back(s.seed);
    streams.push_back(s.stream);
  }
  const auto one_or_all = [&](const char* key, const std::vector<std::uint64_t>& x) {
    if (std::all_of(x.begin(), x.end(), [&](std::uint64_t y) { return y == x.front(); }))
      meta.set(key, x.front());
    else
      meta.set(std::string(key) + "s", x);
  };
  one_or_all("seed", seeds);
  one_or_all("stream", streams);
}

AnalyzeResult run_analyze(const AnalyzeArgs& a) {
  // The grid is checked before any file is read: a bad option costs no reading of large files.
  compare::validate(a.options);
  a.plot.check();
  std::vector<sim::Snapshot> snaps;
  for (const auto& f : a.files) snaps.push_back(sim::read_snapshot(f));
  const compare::Analysis an = compare::analyze_snapshots(snaps, a.files, a.options);
  Provenance meta = Provenance::for_command("analyze");
  meta.set("snapshots", a.files.size()).set("grid", a.options.grid);
  set_snapshot_provenance(meta, snaps);
  // The packing fraction of the analysed run (snapshots of one run share it); DSMC snapshots have no positions.
  const compare::SnapshotPackingFraction phi = compare::packing_fraction_of(snaps.front());
  if (phi.phi)
    meta.set("phi", *phi.phi);
  else
    meta.set("phi", phi.note);
  meta.set("phi_source", phi.note);
  if (!snaps.front().r.empty()) meta.set("box_length", snaps.front().box_length);
  meta.set("method", "moments, KS tests and census of the spins; cell averages and Fourier modes at 2 pi/L "
                     "(docs/analyze.md)");
  AnalyzeResult r{compare::analysis_json(an), meta, std::nullopt};
  if (a.plot.wanted()) r.plot = spin_plot(snaps, meta);
  return r;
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
  if (r.plot) a.plot.draw(*r.plot);
  if (a.output.json) {
    write_output(a.output.out_file, json_text(r.meta, r.analysis));
    return;
  }
  // The provenance first, as in every table; then one line per quantity (the snapshots' taus among them).
  std::string text = r.meta.lines("# ");
  render(r.analysis, "", text);
  write_output(a.output.out_file, text);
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
  a.plot.add_to(c, "the histogram of ln|omega| (spheres per bin on a log axis) with the fitted log-normal and the "
                   "Maxwellian of the same median");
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
