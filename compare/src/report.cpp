#include "roughcool/compare/report.hpp"

#include "roughcool/compare/paper_figures.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <limits>

#include "roughcool/compare/plot.hpp"
#include "roughcool/compare/run_cost.hpp"
#include "roughcool/sim/dsmc.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/output_file.hpp"
#include "roughcool/theory/shear_instability.hpp"
#include "roughcool/version.hpp"
#include "scene_params.hpp"

namespace roughcool::compare {

namespace fs = std::filesystem;

namespace {

std::string replicas_text(int n) { return n == 1 ? std::string("1 replica") : fmt::format("{} replicas", n); }

detail::SceneSpec spec_of(const ReportConfig& c) {
  return detail::SceneSpec{c.material, c.N, c.phi, c.tc, c.seed, c.tau_max, {c.tau_max}, c.dsmc_N};
}
sim::Params simulation_params(const ReportConfig& c) { return detail::md_params(spec_of(c)); }
sim::RunOptions simulation_options(const ReportConfig& c) {
  return detail::md_options(spec_of(c), (fs::path(c.out_dir) / "sim").string());
}
sim::DsmcParams dsmc_params(const ReportConfig& c) { return detail::dsmc_params(spec_of(c)); }

}  // namespace

Report::Report(ReportConfig config) : c_(std::move(config)) {
  validate(c_.material);
  // Everything is checked before anything is written (or an earlier report replaced).
  sim::validate(simulation_params(c_));
  sim::validate(simulation_options(c_));
  sim::validate_replicas(c_.replicas, c_.threads);
  sim::check_run_cost(c_.N, cooling_collision_estimate(c_.material), c_.tau_max, c_.replicas,
                      simulation_params(c_).equilibration);
  if (c_.dsmc_N > 0) try {
      sim::validate(dsmc_params(c_));
      sim::check_run_cost(c_.dsmc_N, cooling_collision_estimate(c_.material), c_.tau_max, c_.replicas);
    } catch (const InvalidParameter& e) {
      if (e.name() != "N") throw;
      throw InvalidParameter("dsmc_N", e.allowed(), static_cast<double>(c_.dsmc_N));
    }
  if (!(c_.tau_max > 0) || !std::isfinite(c_.tau_max)) throw InvalidParameter("tau_max", "(0, inf)", c_.tau_max);
  if (!(c_.histogram_bins >= 1 && c_.histogram_bins <= max_histogram_bins))
    throw InvalidParameter("histogram_bins", fmt::format("an integer in [1, {}]", max_histogram_bins), c_.histogram_bins);
  if (c_.out_dir.empty()) throw InvalidParameter("out_dir", "a directory name", "''");
  create_output_directory(c_.out_dir);
}

void Report::replace_earlier_report() const {
  const fs::path dir(c_.out_dir);
  std::error_code exists_ec;
  if (!c_.replace && fs::exists(dir / "report.md", exists_ec))
    throw sim::DirectoryInUse(
        fmt::format("output directory '{}' holds an earlier report (report.md): replace it or choose another directory",
                    c_.out_dir),
        false);
  for (const char* name : {"report.md", "comparison.csv", "spin_histogram.csv", "cooling.gp", "spin_histogram.gp",
                           "cooling.png", "spin_histogram.png", "gnuplot.log", "sim", "dsmc"}) {
    std::error_code ec;
    fs::remove_all(dir / name, ec);
    if (ec) throw InputError(fmt::format("cannot remove '{}': {}", (dir / name).string(), ec.message()));
  }
}

void Report::theory() {
  // Eq. (23) assumes no floor; with beta_min the asymptotic state is Haff-like for both energies (Sec. 4).
  if (c_.material.beta_min == -1.0) asym_ = asymptotic_state(c_.material);
}

void Report::simulate() {
  const sim::Params p = simulation_params(c_);
  const sim::RunOptions o = simulation_options(c_);
  create_output_directory(o.dir);
  const auto t0 = std::chrono::steady_clock::now();
  const auto results = sim::run_replicas(p, o, c_.replicas, c_.threads);
  sim_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto means = sim::replica_means(results);  // tau, T, T_se, R, R_se, cpp, cpp_se
  std::vector<double> taus;
  for (const auto& m : means) taus.push_back(m[0]);
  CoolingOptions co;
  co.rtol = 1e-10;
  const auto th = cool(c_.material, 1.0, 0.0, taus, co);
  rows_.clear();
  for (std::size_t i = 0; i < means.size(); ++i)
    rows_.push_back({means[i][0], means[i][1], means[i][2], means[i][3], means[i][4], th.points[i].T, th.points[i].R});
  if (c_.dsmc_N > 0) {
    // DSMC has no positions: its deviation from Eq. (18) is the Gaussian-closure error alone.
    const sim::DsmcParams dp = dsmc_params(c_);
    sim::RunOptions od = o;
    od.dir = (fs::path(c_.out_dir) / "dsmc").string();
    create_output_directory(od.dir);
    const auto dres = sim::run_dsmc_replicas(dp, od, c_.replicas, c_.threads);
    const auto dm = sim::replica_means(dres);
    for (std::size_t i = 0; i < rows_.size() && i < dm.size(); ++i) {
      if (dm[i][0] != rows_[i].tau) throw SolverFailure("report: DSMC and simulation time grids differ");
      rows_[i].T_dsmc = dm[i][1];
      rows_[i].T_dsmc_se = dm[i][2];
      rows_[i].R_dsmc = dm[i][3];
      rows_[i].R_dsmc_se = dm[i][4];
    }
    dsmc_snapshots_.clear();
    for (const auto& r : dres)
      if (!r.snapshots.empty()) dsmc_snapshots_.push_back(r.snapshots.back());
  }
  collisions_ = 0;
  final_snapshots_.clear();
  for (const auto& r : results) {
    collisions_ += r.collisions;
    if (!r.snapshots.empty()) final_snapshots_.push_back(r.snapshots.back());
  }
}

void Report::diagnose() {
  std::vector<double> w, v;
  for (const auto& file : final_snapshots_) {
    const auto s = sim::read_snapshot(file);
    for (std::size_t i = 0; i < s.N; ++i)
      for (int d = 0; d < 3; ++d) {
        w.push_back(s.w_phys(i, d));
        v.push_back(s.v_phys(i, d));
      }
  }
  if (w.size() < 6) return;
  spin_ = vector_diagnostics(w);
  vel_ = vector_diagnostics(v);
  hist_ = log_abs_histogram(w, c_.histogram_bins);
  std::vector<double> wd;
  for (const auto& file : dsmc_snapshots_) {
    const auto s = sim::read_snapshot(file);
    for (std::size_t i = 0; i < s.N; ++i)
      for (int d = 0; d < 3; ++d) wd.push_back(s.w_phys(i, d));
  }
  if (wd.size() >= 6) dsmc_spin_ = vector_diagnostics(wd);
  const detail::FinalDiagnostics d = detail::diagnose_snapshots(final_snapshots_);
  snap_ = SnapshotSummary{static_cast<int>(d.md.size()), d.homogeneous, d.spin_replicas, d.lognormal_consistent,
                          d.flow.median, d.flow.median_se, d.fast_share.median, d.fast_share.median_se};
}

namespace {

void write_text(const fs::path& p, const std::string& text) { write_file_atomically(p.string(), text); }

std::string fmt_ratio(double a, double b) { return b > 0 ? fmt::format("{:.4f}", a / b) : "-"; }
// A statistic of a distribution; "undefined" where it is 0/0 (all spins exactly 0 at mu = 0 and R(0) = 0).
std::string stat(double x) { return std::isfinite(x) ? fmt::format("{:.4g}", x) : std::string("undefined"); }

}  // namespace

Provenance Report::provenance() const {
  const auto& c = c_;
  Provenance p = Provenance::for_command("report");
  p.set("scene", c.scene).material(c.material).set("N", c.N).set("phi", c.phi)
      .set("phi_reading", describe_packing_fraction(c.phi)).set("tc", c.tc)
      .set("tau_max", c.tau_max).set("replicas", c.replicas).set("seed", c.seed)
      .set("theory", "Eq. (18) closed form, gsl-rk8pd, rtol 1e-10")
      .set("simulation", "event-driven molecular dynamics, the paper's protocol (docs/sim.md)")
      .set("dsmc", c.dsmc_N > 0 ? fmt::format("DSMC of the homogeneous Boltzmann-Enskog equation, {} particles x {} "
                                              "replicas, seed {}", c.dsmc_N, c.replicas, c.seed)
                                : std::string("none (dsmc_N = 0)"));
  record(p, box_shear_stability(c.material, c.N, c.phi));
  return p;
}

Plot Report::cooling_plot() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool dsmc = c_.dsmc_N > 0, se = c_.replicas > 1;
  Plot p;
  p.title = fmt::format("{} scene: eps = {}, mu = {}, beta0 = {}; theory (lines) against event-driven MD (N = {}, "
                        "{}){}", c_.scene, c_.material.eps, c_.material.mu, c_.material.beta0, c_.N,
                        replicas_text(c_.replicas), dsmc ? fmt::format(" and DSMC (N = {})", c_.dsmc_N) : std::string());
  p.provenance = provenance().set("content", "theory vs simulation");
  PlotData d{{"tau", "T_sim", "T_se", "R_sim", "R_se", "T_theory", "R_theory", "T_dsmc", "R_dsmc", "T_sim_ratio",
              "R_sim_ratio", "T_dsmc_ratio", "R_dsmc_ratio"},
             {}};
  for (const auto& r : rows_) {
    const double Td = dsmc ? r.T_dsmc : nan, Rd = dsmc ? r.R_dsmc : nan;
    d.rows.push_back({r.tau, r.T_sim, se ? r.T_se : nan, r.R_sim, se ? r.R_se : nan, r.T_theory, r.R_theory, Td,
                      Rd, r.T_sim / r.T_theory, r.R_sim / r.R_theory, Td / r.T_theory, Rd / r.R_theory});
  }
  p.data = {d};
  const CurveStyle sim = se ? CurveStyle::error_bars : CurveStyle::points;
  Panel energies{"cooling curves", "tau", "T, R", AxisScale::automatic, AxisScale::automatic};
  energies.key = "bottom left";
  energies.curves = {{0, 1, 6, 0, CurveStyle::lines, "T theory (Eq. 18)", 1},
                     {0, 1, 7, 0, CurveStyle::lines, "R theory", 2},
                     {0, 1, 2, se ? 3 : 0, sim, "T simulation", 1},
                     {0, 1, 4, se ? 5 : 0, sim, "R simulation", 2}};
  Panel ratio{"simulation / theory", "tau", "ratio to Eq. (18)", AxisScale::automatic, AxisScale::linear};
  ratio.key = "top left";
  ratio.y_line = 1;
  ratio.curves = {{0, 1, 10, 0, CurveStyle::points, "T MD", 1}, {0, 1, 11, 0, CurveStyle::points, "R MD", 2}};
  if (dsmc) {
    energies.curves.push_back({0, 1, 8, 0, CurveStyle::points, "T DSMC", 1, 2});
    energies.curves.push_back({0, 1, 9, 0, CurveStyle::points, "R DSMC", 2, 2});
    ratio.curves.push_back({0, 1, 12, 0, CurveStyle::points, "T DSMC", 1, 2});
    ratio.curves.push_back({0, 1, 13, 0, CurveStyle::points, "R DSMC", 2, 2});
  }
  p.panels = {energies, ratio};
  return p;
}

Plot Report::histogram_plot() const {
  Plot p;
  p.title = fmt::format("{} scene: histogram of ln|omega| at tau = {} ({} spheres pooled; cf. the paper's Fig. 9)",
                        c_.scene, c_.tau_max, spin_.n);
  p.provenance = provenance().set("content", fmt::format("histogram of ln|omega| at tau = {}", c_.tau_max));
  // Counts on a log axis: the few fast spinners that hold much of the rotational energy stay visible.
  const double scale = double(spin_.n) * hist_.bin_width;
  PlotData d{{"ln_abs_omega", "count", "maxwell_expected", "lognormal_expected"}, {}};
  for (std::size_t i = 0; i < hist_.centre.size(); ++i)
    d.rows.push_back({hist_.centre[i], hist_.density[i] * scale, hist_.maxwell[i] * scale,
                      hist_.lognormal[i] * scale});
  p.data = {d};
  Panel h{"spheres per bin (log scale)", "ln |omega|", "spheres per bin", AxisScale::linear, AxisScale::log};
  h.key = "top left";
  h.y_min = 0.5;
  h.curves = {{0, 1, 2, 0, CurveStyle::steps, "simulation", 1},
              {0, 1, 3, 0, CurveStyle::lines, "Maxwellian (same <omega^2>)", 2},
              {0, 1, 4, 0, CurveStyle::lines, "log-normal fit", 3, 2}};
  p.panels = {h};
  return p;
}

void Report::write() const {
  const auto header = [this](const std::string& what) { return provenance().set("content", what).lines("# "); };
  const fs::path dir(c_.out_dir);
  // comparison table
  std::string csv = header("theory vs simulation");
  csv += "tau,T_sim,T_se,R_sim,R_se,T_theory,R_theory,T_dsmc,T_dsmc_se,R_dsmc,R_dsmc_se\n";
  // One replica has no standard error: its cells stay empty (an empty cell is "no value", 0 would claim one).
  // Without DSMC its cells stay empty too.
  const auto se = [this](double x) { return c_.replicas > 1 ? fmt::format("{:.4g}", x) : std::string(); };
  const auto dsmc = [this](double x) { return c_.dsmc_N > 0 ? fmt::format("{:.10g}", x) : std::string(); };
  const auto dsmc_se = [&](double x) { return c_.dsmc_N > 0 ? se(x) : std::string(); };
  for (const auto& r : rows_)
    csv += fmt::format("{:.10g},{:.10g},{},{:.10g},{},{:.10g},{:.10g},{},{},{},{}\n", r.tau, r.T_sim, se(r.T_se),
                       r.R_sim, se(r.R_se), r.T_theory, r.R_theory, dsmc(r.T_dsmc), dsmc_se(r.T_dsmc_se),
                       dsmc(r.R_dsmc), dsmc_se(r.R_dsmc_se));
  write_text(dir / "comparison.csv", csv);
  std::string hcsv = header(fmt::format("histogram of ln|omega| at tau = {}", c_.tau_max));
  hcsv += "ln_abs_omega,density,maxwell,lognormal\n";
  for (std::size_t i = 0; i < hist_.centre.size(); ++i)
    hcsv += fmt::format("{:.8g},{:.8g},{:.8g},{:.8g}\n", hist_.centre[i], hist_.density[i], hist_.maxwell[i],
                        hist_.lognormal[i]);
  write_text(dir / "spin_histogram.csv", hcsv);

  // plots
  const Plot plots[] = {cooling_plot(), histogram_plot()};
  const char* names[] = {"cooling.png", "spin_histogram.png"};
  bool plotted = c_.plots && gnuplot_available();
  std::string log;
  for (int i = 0; i < 2; ++i) {
    const std::string png = (dir / names[i]).string();
    if (!plotted) {
      write_plot_script(plots[i], png);
      continue;
    }
    // gnuplot's warnings (a font it substitutes, an empty histogram) go to gnuplot.log, not to our stderr.
    try {
      log += write_plot(plots[i], png);
    } catch (const InputError& e) {
      log += std::string(e.what()) + "\n";
      write_plot_script(plots[i], png);
      plotted = false;
    }
  }
  if (c_.plots) write_text(dir / "gnuplot.log", log);

  // report
  const auto& m = c_.material;
  std::string md = fmt::format("# roughcool report: {}\n\n", c_.scene);
  md += fmt::format("roughcool {} · eps = {}, mu = {}, beta0 = {}, beta_min = {}, q = {} · N = {}, phi = {}, t_c = {}, "
                    "{}, seed {} · tau_max = {}\n\n",
                    roughcool::version, m.eps, m.mu, m.beta0, m.beta_min, m.q, c_.N, c_.phi, c_.tc, replicas_text(c_.replicas),
                    c_.seed, c_.tau_max);
  md += "## Asymptotic state of the theory (Eq. 23)\n\n";
  if (m.beta_min > -1.0) {
    md += "With a floor beta_min > -1 both energies decay like Haff's law at late times (paper Sec. 4).\n\n";
  } else {
    md += fmt::format("Phase: **{}**. Stationary ratios k = R/T:", enum_name(asym_.phase));
    if (asym_.zeros.empty()) md += " none (R/T grows without bound: rotational energy survives).";
    for (const auto& z : asym_.zeros) md += fmt::format(" {:.6g} ({})", z.k, enum_name(z.stability));
    md += "\n\n";
  }
  {
    const BoxShearStability b = box_shear_stability(m, c_.N, c_.phi);
    const auto ratio = [](const std::optional<double>& x) { return x ? fmt::format("{:.3g}", *x) : std::string("-"); };
    md += fmt::format("## Shear instability of the box\n\nBox side L = {:.4g} diameters; L/L_c = {} at the start of "
                      "cooling (T_rot = 0), {} at the stationary ratio of the theory. Above 1 a shear (vortex) mode "
                      "of the box grows and the state goes inhomogeneous, which the homogeneous theory does not "
                      "describe ({}).\n\n",
                      b.L, ratio(b.L_over_Lc_start),
                      b.L_over_Lc_hcs ? ratio(b.L_over_Lc_hcs) : fmt::format("{} ({})", "-", b.why_no_hcs), b.method);
  }
  md += fmt::format("## Cooling: theory against simulation\n\n{} collisions in {:.1f} s ({:.3g} collisions/s).\n\n",
                    collisions_, sim_seconds_, sim_seconds_ > 0 ? collisions_ / sim_seconds_ : 0.0);
  if (plotted) md += "![cooling](cooling.png)\n\n";
  if (c_.dsmc_N > 0)
    md += fmt::format("DSMC of the homogeneous Boltzmann-Enskog equation ({} particles x {}) has no positions: "
                      "its deviation from the theory is the Gaussian-closure error alone. Where the event-driven simulation "
                      "departs from DSMC, space is involved (finite size, spatial structure): `roughcool analyze` on "
                      "its snapshots measures whether the gas stayed homogeneous.\n\n",
                      c_.dsmc_N, replicas_text(c_.replicas));
  md += "| tau | T sim | ± | T theory | T sim/theory | T DSMC/theory | R sim | ± | R theory | R sim/theory | R DSMC/theory |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  // With one replica there is no spread to estimate: the error column says so instead of "0".
  // Without DSMC (dsmc_N = 0) its columns say so instead of a ratio of 0.
  const auto dsmc_ratio = [&](double a, double b) { return c_.dsmc_N > 0 ? fmt_ratio(a, b) : std::string("-"); };
  const auto error_bar = [&](double se) { return c_.replicas > 1 ? fmt::format("{:.2g}", se) : std::string("-"); };
  for (const auto& r : rows_)
    md += fmt::format("| {:.4g} | {:.5g} | {} | {:.5g} | {} | {} | {:.5g} | {} | {:.5g} | {} | {} |\n", r.tau,
                      r.T_sim, error_bar(r.T_se), r.T_theory, fmt_ratio(r.T_sim, r.T_theory),
                      dsmc_ratio(r.T_dsmc, r.T_theory), r.R_sim, error_bar(r.R_se), r.R_theory,
                      fmt_ratio(r.R_sim, r.R_theory), dsmc_ratio(r.R_dsmc, r.R_theory));
  if (c_.replicas == 1) md += "\nOne replica: no error bar (± needs two or more replicas).\n";
  {
    const auto g = [](double x) { return std::isfinite(x) ? fmt::format("{:.3g}", x) : std::string("-"); };
    md += fmt::format(
        "\n## The final snapshots (roughcool analyze, grid 4)\n\nEvery replica's final event-driven snapshot "
        "analysed: median over the {} replicas (spread of the median).\n\n| quantity | value |\n|---|---|\n"
        "| flow_energy_fraction | {} ({}) |\n| homogeneous | {} of {} |\n| fast_spinner_share | {} ({}) |\n"
        "| log-normal KS verdict: consistent in | {} of {} |\n",
        snap_.replicas, g(snap_.flow_median), g(snap_.flow_spread), snap_.homogeneous, snap_.replicas,
        g(snap_.fast_share_median), g(snap_.fast_share_spread), snap_.lognormal_consistent, snap_.spin_replicas);
  }
  md += fmt::format("\n## Gaussian breakdown at tau = {} (final snapshots, {} particles pooled)\n\n", c_.tau_max, spin_.n);
  if (!std::isfinite(spin_.kurtosis_component))
    md += "Every angular velocity is exactly 0 (mu = 0 with R(0) = 0 makes no spin), so the spin statistics are "
          "undefined and the histogram of ln|omega| is empty.\n\n";
  md += "| quantity | angular velocity | velocity | Maxwellian |\n|---|---|---|---|\n";
  md += fmt::format("| kurtosis per component | {} | {} | 3 |\n", stat(spin_.kurtosis_component), stat(vel_.kurtosis_component));
  if (dsmc_spin_.n > 0)
    md += fmt::format("| kurtosis per component, DSMC ({} particles) | {} | | 3 |\n", dsmc_spin_.n,
                      stat(dsmc_spin_.kurtosis_component));
  md += fmt::format("| <u^4>/<u^2>^2 | {} | {} | 5/3 |\n", stat(spin_.kurtosis_norm), stat(vel_.kurtosis_norm));
  md += fmt::format("| Sonine a2 | {} | {} | 0 |\n", stat(spin_.a2), stat(vel_.a2));
  md += fmt::format("| KS distance from Maxwell | {:.4g} | {:.4g} | ~{:.2g} (sampling) |\n", spin_.ks_maxwell,
                    vel_.ks_maxwell, spin_.n > 0 ? 0.87 / std::sqrt(double(spin_.n)) : 0.0);
  md += fmt::format("| KS distance from fitted log-normal | {:.4g} | {:.4g} | - |\n", spin_.ks_lognormal, vel_.ks_lognormal);
  md += fmt::format("| share of energy in top 1 % | {:.4g} | {:.4g} | {:.4g} |\n", spin_.top1_energy_fraction,
                    vel_.top1_energy_fraction, spin_.top1_energy_fraction_maxwell);
  md += fmt::format("| log-normal fit of |omega|: mu, sigma | {:.4g}, {:.4g} | | |\n\n", spin_.lognormal_mu,
                    spin_.lognormal_sigma);
  if (plotted) md += "![histogram of ln|omega|](spin_histogram.png)\n\n";
  md += "Files: `comparison.csv`, `spin_histogram.csv` (with metadata), `cooling.gp`, `spin_histogram.gp`, `sim/` "
        "(snapshots).\n";
  write_text(dir / "report.md", md);
}

Material scene_material(Scene scene) {
  switch (scene) {
    case Scene::fig2: return {0.9, 0.5, 0.5, -1.0, 0.4};
    case Scene::fig3: return {0.3, 0.2, 0.5, -1.0, 0.4};
    case Scene::fig8: return {0.87, 0.25, 0.43, -1.0, 0.4};
    case Scene::fig10: return {0.3, 0.2, 0.5, -0.9, 0.4};
  }
  return {};
}

}  // namespace roughcool::compare

namespace roughcool::compare {

// Measured (docs/paper.md, "Fig. 10 and t_c"): at phi = 0.101, beta_min = -0.9, seed 1, the run without t_c
// collapses at tau = 2.6e6; with t_c = 1e-4 it reaches tau = 1e7 with 0.23 % of its collisions made elastic, and
// t_c = 1e-3 changes T and R at tau = 1e7 by 3 % and 1 %.
const char* const fig10_tc_rule =
    "t_c = 1e-4 tau for every beta_min (the smallest decade of the ladder 1e-4, 1e-3, 1e-2 with which the run that "
    "collapses without t_c, phi = 0.101, beta_min = -0.9, reaches tau = 1e7; it makes 0.23 % of the collisions "
    "elastic, and ten times more changes T and R there by 3 % and 1 %); an explicit t_c overrides it";

}  // namespace roughcool::compare
