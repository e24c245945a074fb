// roughcool report: theory against simulation for one scene of the paper, with Gaussian-breakdown diagnostics.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <memory>

#include <iostream>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/compare/report.hpp"
#include "roughcool/compare/run_cost.hpp"
#include "roughcool/sim/run.hpp"
#include "series_output.hpp"
#include "roughcool/sim/protocol.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {
namespace {

using compare::Scene;
using compare::scene_material;

struct ReportArgs : CommandArgs {
  MaterialOptions material;
  compare::ReportConfig config;
  Scene scene = Scene::fig2;
  compare::PaperDensity paper_density = compare::PaperDensity::diameter;
  bool no_plots = false;
  bool json = false;
};

// The report's library writes its directory (tables, plots, report.md) as it runs; what is left is the summary.
struct ReportResult {
  std::shared_ptr<compare::Report> report;
};

ReportResult run_report(const ReportArgs& a) {
  Material m = scene_material(a.scene);
  const std::string scene(enum_name(a.scene));
  // Explicit material options override the scene, and the title says so: the run is no longer the paper's scene.
  std::string changed;
  const auto override_with = [&](const char* flag, double& field, double value) {
    if (!a.was_given(flag)) return;
    field = value;
    changed += fmt::format("{}{} = {}", changed.empty() ? " with " : ", ", flag + 2, value);
  };
  override_with("--eps", m.eps, a.material.m.eps);
  override_with("--mu", m.mu, a.material.m.mu);
  override_with("--beta0", m.beta0, a.material.m.beta0);
  override_with("--beta-min", m.beta_min, a.material.m.beta_min);
  override_with("--q", m.q, a.material.m.q);
  validate(m);
  compare::ReportConfig c = a.config;
  if (a.was_given("--phi") && a.was_given("--paper-density"))
    throw InputError("--phi and --paper-density both set the packing fraction: give one of them");
  if (!a.was_given("--phi")) c.phi = compare::paper_packing_fraction(a.paper_density);
  c.material = m;
  // Fig. 10: t_c by the documented rule unless --tc is given.
  if (a.scene == Scene::fig10 && !a.was_given("--tc")) c.tc = compare::fig10_tc;
  c.scene = scene + changed;
  c.plots = !a.no_plots;
  if (c.out_dir.empty()) c.out_dir = "report-" + scene;
  auto report = std::make_shared<compare::Report>(c);  // validated: the cost below is of a run that will go ahead
  // The work by Eq. (18) at the engines' single-core rates (docs/benchmarks.md), the replicas shared among the cores.
  const double md = sim::estimated_run_collisions(c.N, compare::cooling_collision_estimate(m), c.tau_max, c.replicas,
                                                  sim::Params{}.equilibration);
  const double dsmc = c.dsmc_N > 0 ? sim::estimated_run_collisions(c.dsmc_N, compare::cooling_collision_estimate(m),
                                                                    c.tau_max, c.replicas)
                                   : 0.0;
  const int parallel = parallel_replicas(c.replicas, c.threads);
  announce_long_work("report",
                     fmt::format("about {:.2g} event-driven and {:.2g} DSMC collisions (by Eq. (18)), at {:.1g} and "
                                 "{:.1g} collisions per second on {}",
                                 md, dsmc, single_core_collision_rate(false, c.N), single_core_collision_rate(true, c.dsmc_N),
                                 parallel == 1 ? std::string("one core") : fmt::format("each of {} cores", parallel)),
                     (md / single_core_collision_rate(false, c.N) +
                      (c.dsmc_N > 0 ? dsmc / single_core_collision_rate(true, c.dsmc_N) : 0.0)) / parallel);
  report->run();
  return {report};
}

// What analyze measured on the final snapshots; NaN (fewer than two replicas) as null.
nlohmann::ordered_json snapshot_json(const compare::SnapshotSummary& s) {
  const auto n = [](double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); };
  return {{"replicas", s.replicas},
          {"flow_energy_fraction_median", n(s.flow_median)},
          {"flow_energy_fraction_spread", n(s.flow_spread)},
          {"homogeneous_replicas", s.homogeneous},
          {"fast_spinner_share_median", n(s.fast_share_median)},
          {"fast_spinner_share_spread", n(s.fast_share_spread)},
          {"lognormal_consistent_replicas", s.lognormal_consistent},
          {"spin_replicas", s.spin_replicas}};
}

void write_report(const ReportResult& r, const ReportArgs& a) {
  const compare::Report& report = *r.report;
  const compare::ReportConfig& c = report.config();
  const Material& m = c.material;
  const auto& last = report.comparison().back();
  if (a.json) {
    nlohmann::ordered_json zeros = nlohmann::ordered_json::array();
    for (const auto& z : report.asymptotic().zeros) zeros.push_back(z.k);
    // One replica has no standard error: null, not 0.
    const auto se = [&](double x) { return c.replicas > 1 ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); };
    print_json(report.provenance(), {{"report", c.out_dir + "/report.md"},
                                {"phase", m.beta_min > -1 ? "haff (floor)" : std::string(enum_name(report.asymptotic().phase))},
                                {"k", zeros},
                                {"tau", last.tau},
                                {"T_sim", last.T_sim}, {"T_se", se(last.T_se)}, {"T_theory", last.T_theory},
                                {"R_sim", last.R_sim}, {"R_se", se(last.R_se)}, {"R_theory", last.R_theory},
                                {"spin_kurtosis", report.spin().kurtosis_component},
                                {"spin_top1_energy_share", report.spin().top1_energy_fraction},
                                {"snapshots", snapshot_json(report.snapshots())},
                                {"collisions", report.collisions()}});
    return;
  }
  std::cout << fmt::format(
      "roughcool report {}: eps={} mu={} beta0={} | theory phase: {}\n"
      "  tau = {:.4g}: T sim/theory = {:.4f}, R sim/theory = {}; spin kurtosis {} (Gaussian 3), "
      "top-1% energy share {:.3g} (Maxwell {:.3g})\n  {} collisions in {:.1f} s; wrote {}/report.md\n",
      c.scene, m.eps, m.mu, m.beta0, m.beta_min > -1 ? "Haff (floor)" : enum_name(report.asymptotic().phase), last.tau,
      last.T_sim / last.T_theory,
      last.R_theory > 0 ? fmt::format("{:.4f}", last.R_sim / last.R_theory) : std::string("- (R = 0)"),
      std::isfinite(report.spin().kurtosis_component) ? fmt::format("{:.3g}", report.spin().kurtosis_component)
                                                       : std::string("undefined (no spin)"), report.spin().top1_energy_fraction, report.spin().top1_energy_fraction_maxwell,
      report.collisions(), report.simulation_seconds(), c.out_dir);
}

void add_report_options(CLI::App& cmd, ReportArgs& a) {
  CLI::App* c = &cmd;
  ReportArgs* args = &a;
  add_enum_option(*c, "--scene", args->scene, "fig2 (rough phase), fig3 (smooth phase), fig8 (cellulose acetate), fig10 (the fig3 "
                  "material with beta_min = -0.9; t_c by the rule of docs/paper.md unless --tc is given)");
  args->material.add_to(*c);
  c->add_option("--N", args->config.N, "particles per replica")
      ->transform(count_in_range("N", 2))
      ->capture_default_str();
  c->add_option("--phi", args->config.phi, "packing fraction N (pi/6) a^3 / L^3 (default: --paper-density)");
  add_enum_option(*c, "--paper-density", args->paper_density,
                  "which reading of the paper's rho = 0.101 sets the packing fraction: diameter (a the diameter, as "
                  "the paper defines it: phi = 0.012625) or radius (phi = 0.101)");
  c->add_option("--tc", args->config.tc, "t_c model duration in units of tau (0 = off; fig10: the rule's value)")->capture_default_str();
  c->add_option("--tau-max", args->config.tau_max, "end of the run and time of the diagnosed snapshot")
      ->capture_default_str();
  c->add_option("--replicas", args->config.replicas, "independent simulations (stream ids 0..M-1), at most " + std::to_string(sim::max_replicas))
      ->transform(count_in_range("replicas", 1, sim::max_replicas))
      ->capture_default_str();
  c->add_option("--dsmc-N", args->config.dsmc_N, "particles per DSMC replica (homogeneous Boltzmann-Enskog); 0 = no DSMC")
      ->transform(count_in_range("dsmc-N", 0))
      ->capture_default_str();
  c->add_option("--threads", args->config.threads, "threads for the replicas (0 = all cores)")
      ->transform(count_in_range("threads", 0, sim::max_threads))
      ->capture_default_str();
  c->add_option("--seed", args->config.seed, "random seed of the simulations")
      ->transform(seed_value())
      ->capture_default_str();
  c->add_option("--bins", args->config.histogram_bins,
                fmt::format("bins of the ln|omega| histogram, at most {}", compare::max_histogram_bins))
      ->transform(count_in_range("bins", 1, compare::max_histogram_bins))
      ->capture_default_str();
  c->add_option("-o,--out", args->config.out_dir, "output directory (default report-SCENE)");
  c->add_flag("--json", args->json, "print one JSON object on stdout (parameters, version, key results) "
                                    "instead of the summary");
  c->add_flag("--no-plots", args->no_plots, "write the gnuplot scripts but do not run gnuplot");
  c->add_flag("--force", args->config.replace,
              "replace an earlier report in the output directory (otherwise such a directory is refused)");
}

const RegisterCommand reg = command<ReportArgs, ReportResult>(
    "report",
    "Theory against simulation for a scene of the paper: the HCS cooling curve (Eq. 18) and asymptotic state "
    "(Eq. 23) against event-driven simulations of the paper's protocol (Sec. 3.2), with Gaussian-breakdown "
    "diagnostics of the final snapshots (spin kurtosis, log-normal fit, histogram of ln|omega| as in Fig. 9). "
    "Writes DIR/report.md with CSV tables, gnuplot scripts and PNG plots.",
    add_report_options, run_report, write_report);

}  // namespace
}  // namespace roughcool::app
