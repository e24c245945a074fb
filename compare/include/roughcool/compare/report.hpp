#pragma once
// Theory against simulation for one scene: the HCS cooling curve (Eq. 18), the asymptotic state (Eq. 23),
// event-driven simulations of the paper's protocol, and the Gaussian-breakdown diagnostics of the final
// snapshots, written as CSV tables, gnuplot plots and a Markdown report. The driver reads like the method:
//   Report r(config); r.run();   // theory(), simulate(), diagnose(), write()
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "roughcool/compare/diagnostics.hpp"
#include "roughcool/compare/plot.hpp"
#include "roughcool/sim/simulation.hpp"
#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/enum_names.hpp"
#include "roughcool/theory/material.hpp"
#include "roughcool/theory/provenance.hpp"

namespace roughcool::compare {

/// The paper's simulated scenes: Fig. 2 (rough phase), Fig. 3 (smooth phase), Fig. 8 (cellulose acetate,
/// intermediate phase), Fig. 10 (the Fig. 3 material with a floor beta_min, here -0.9).
enum class Scene { fig2, fig3, fig8, fig10 };

/// The material of a scene, as the paper gives it (q = 0.4; no beta_min floor but in fig10).
Material scene_material(Scene scene);

/// The floors of the Fig. 10 family, from the closest to -1 to beta0 (where beta is constant).
inline constexpr double fig10_beta_min[] = {-0.99, -0.9, -0.5, 0.5};

/// The t_c of the event-driven runs of a Fig. 10 scene, in units of tau, by the rule fig10_tc_rule: the smallest
/// decade at which a run that collapses without t_c runs through (docs/paper.md gives the measurements).
inline constexpr double fig10_tc = 1e-4;
extern const char* const fig10_tc_rule;

/// The two readings of the paper's density (sim/simulation.hpp; docs/compare.md gives the evidence for the default,
/// diameter), by name: --paper-density of sim, report and paper.
using sim::PaperDensity;
using sim::paper_packing_fraction;
using sim::describe_packing_fraction;

}  // namespace roughcool::compare

template <>
struct roughcool::EnumNames<roughcool::compare::Scene> {
  static constexpr std::string_view parameter = "scene";
  static constexpr std::array table{EnumName{compare::Scene::fig2, "fig2"}, EnumName{compare::Scene::fig3, "fig3"},
                                    EnumName{compare::Scene::fig8, "fig8"},
                                    EnumName{compare::Scene::fig10, "fig10"}};
};

namespace roughcool::compare {

/// Bins of the ln|omega| histogram at the most (more would only be empty bins: the pooled snapshots hold ~1e5 spins).
inline constexpr int max_histogram_bins = 10000;

struct ReportConfig {
  std::string scene = "fig2";   ///< label used in titles and file names
  Material material{0.9, 0.5, 0.5, -1.0, 0.4};
  std::size_t N = 3250;         ///< particles per replica (paper: 3250)
  double phi = 0.101 / 8;       ///< packing fraction: the paper's rho = 0.101 with a the diameter (PaperDensity)
  double tc = 0.0;              ///< t_c model duration (units of tau), 0 = off
  double tau_max = 1e4;
  int replicas = 2;
  std::size_t dsmc_N = 20000;   ///< particles per DSMC replica (homogeneous Boltzmann-Enskog); 0 = no DSMC
  int threads = 0;              ///< 0 = all cores
  std::uint64_t seed = 1;
  int histogram_bins = 40;     ///< in [1, max_histogram_bins]
  std::string out_dir;          ///< where everything is written (created)
  bool plots = true;            ///< run gnuplot (if installed) on the written scripts
  bool replace = false;         ///< replace an earlier report in out_dir (otherwise refused: sim::DirectoryInUse)
};

/// One time of the comparison: simulation mean and standard error over replicas, theory from Eq. (18).
struct ComparisonRow {
  double tau = 0, T_sim = 0, T_se = 0, R_sim = 0, R_se = 0, T_theory = 0, R_theory = 0;
  double T_dsmc = 0, T_dsmc_se = 0, R_dsmc = 0, R_dsmc_se = 0;  ///< 0 when DSMC is off
};

/// What roughcool analyze (grid 4) measures on the final event-driven snapshot of each replica: medians over the
/// replicas with the spread of the median (NaN with fewer than two), and counts.
struct SnapshotSummary {
  int replicas = 0, homogeneous = 0, spin_replicas = 0, lognormal_consistent = 0;
  double flow_median = std::numeric_limits<double>::quiet_NaN(), flow_spread = std::numeric_limits<double>::quiet_NaN();
  double fast_share_median = std::numeric_limits<double>::quiet_NaN(),
         fast_share_spread = std::numeric_limits<double>::quiet_NaN();
};

class Report {
 public:
  explicit Report(ReportConfig config);

  void run() {
    replace_earlier_report();
    theory();
    simulate();
    diagnose();
    write();
  }

  /// With `replace`, removes the files an earlier report left in the output directory (report.md, its tables,
  /// scripts, plots, gnuplot.log, sim/ and dsmc/), so that nothing of it stays beside the new one; other files are
  /// kept. Without, a directory holding an earlier report is refused (sim::DirectoryInUse), as runs are.
  void replace_earlier_report() const;
  void theory();    ///< asymptotic state; the cooling curve is evaluated on the simulation's grid in simulate()
  void simulate();  ///< replicas of the event-driven simulation and of DSMC, then Eq. (18) at the same times
  void diagnose();  ///< spin and velocity diagnostics of the pooled final snapshots, and their analysis per replica
  void write() const;

  const ReportConfig& config() const { return c_; }
  /// What made the report: program, version, scene, material, simulation and DSMC parameters, theory method.
  /// Every table's header and the command's JSON carry it.
  Provenance provenance() const;
  /// The plots of write(): cooling curves with the ratio to the theory (log-log), and the ln|omega| histogram
  /// as counts on a log axis with the Maxwellian and the fitted log-normal.
  Plot cooling_plot() const;
  Plot histogram_plot() const;
  const AsymptoticState& asymptotic() const { return asym_; }
  const std::vector<ComparisonRow>& comparison() const { return rows_; }
  const VectorDiagnostics& spin() const { return spin_; }
  const VectorDiagnostics& velocity() const { return vel_; }
  const VectorDiagnostics& dsmc_spin() const { return dsmc_spin_; }
  const LogHistogram& spin_histogram() const { return hist_; }
  const SnapshotSummary& snapshots() const { return snap_; }
  std::uint64_t collisions() const { return collisions_; }
  double simulation_seconds() const { return sim_seconds_; }

 private:
  ReportConfig c_;
  AsymptoticState asym_;
  std::vector<ComparisonRow> rows_;
  std::vector<std::string> final_snapshots_, dsmc_snapshots_;
  VectorDiagnostics spin_, vel_, dsmc_spin_;
  LogHistogram hist_;
  SnapshotSummary snap_;
  std::uint64_t collisions_ = 0;
  double sim_seconds_ = 0;
};

}  // namespace roughcool::compare
