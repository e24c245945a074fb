#pragma once
// The figures of roughcool paper (paper.hpp): the simulated scenes, their statistics and verdicts, and one
// function per figure. Internal to the paper driver; the statistics are public for their tests.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <string>
#include <vector>

#include "roughcool/compare/analyze.hpp"
#include "roughcool/compare/paper.hpp"
#include "roughcool/sim/protocol.hpp"
#include "roughcool/theory/shear_instability.hpp"
#include "roughcool/theory/material.hpp"

namespace roughcool::compare::detail {

/// Spheres per event-driven replica (the paper's 3250).
inline constexpr std::size_t paper_md_N = 3250;
/// Particles and replicas of DSMC: more than MD has, because DSMC is cheap and its difference from the theory (the
/// closure error, a few per cent) must be resolved to tell it from a difference that MD alone has.
inline std::size_t paper_dsmc_N(bool quick) { (void)quick; return 20000; }
inline int paper_dsmc_replicas(bool quick, int md_replicas) { return std::max(md_replicas, quick ? 4 : 8); }

/// One simulated scene: the event-driven simulation and DSMC of one material to tau_max.
struct SimulatedScene {
  int figure = 0;
  std::string name;             ///< "fig02", "fig10_bmin-0.9": its directory under runs/
  std::string label;            ///< for titles and tables
  Material material;
  double phi = 0.012625;
  double tau_max = 1e4;
  double tc = 0;                ///< t_c of the event-driven runs (tau units)
  std::vector<double> snapshot_tau;  ///< increasing, the last one tau_max
  int replicas = 2;
  std::uint64_t seed = 1;
  std::size_t dsmc_N = 20000;
  int dsmc_replicas = 4;
};

/// Every simulated scene of the run: Figs. 2, 3, 8 (whose snapshots make Fig. 9) and the beta_min family of Fig. 10.
std::vector<SimulatedScene> paper_scenes(bool quick, int replicas, std::uint64_t seed, sim::PaperDensity density);
/// InvalidParameter for a scene the engines would refuse (checked before anything runs).
void validate(const SimulatedScene& s);
/// How Fig. 10 chooses t_c, in words (provenance and docs).
std::string tc_rule_text();

/// Mean, standard error, median and its standard error of per-replica values. The median's standard error is
/// 1.2533 times 1.4826 MAD / sqrt(n): the normal-law value, from the median absolute deviation so that one
/// replica far out does not set it.
struct Spread {
  std::size_t n = 0;
  double mean = 0, se = 0, median = 0, median_se = 0;
};
Spread spread(std::vector<double> x);

/// The spatial and spin diagnostics (roughcool analyze, grid 4) of the final event-driven snapshot of each replica:
/// medians and spreads over the replicas, and counts.
struct FinalDiagnostics {
  std::vector<SnapshotAnalysis> md;
  Spread flow, fast_share, S_kmin, local_T;
  int homogeneous = 0;
  int lognormal_consistent = 0, spin_replicas = 0;  ///< replicas whose ln|omega| passes the log-normal KS test
  std::vector<std::string> inhomogeneous_by;
  BoxShearStability box;  ///< set by the caller (it needs the material and the box)
};
FinalDiagnostics diagnose_snapshots(const std::vector<std::string>& files);

/// A number the paper prints, with where: a row of docs/paper-printed-values.csv (the build reads it).
struct PrintedValue {
  int figure;            ///< the figure whose caption prints it
  const char* quantity;  ///< "mu1" or "mu2"
  double eps, beta0;     ///< of the caption
  double value;
  const char* text;      ///< as printed (its digits)
  const char* where;     ///< "caption of Fig. 5 (...)"
};
std::span<const PrintedValue> paper_printed_values();
/// The value of `quantity` the caption of `figure` prints; nullptr / SolverFailure when it prints none.
const PrintedValue* find_paper_printed(int figure, std::string_view quantity);
const PrintedValue& paper_printed(int figure, std::string_view quantity);

/// The one statistic of a ratio over replicas that the verdict, its text, the tables and the JSON all show. Either
/// the mean and its standard error ("1.024 ± 0.004"), or, where the values are tail-dominated and spread over
/// decades, the median of ln x and its spread (Spread::median_se of ln x), shown as the geometric median
/// exp(median ln x) times-or-divided-by the factor exp(spread) ("1.4e+03 ×/÷ 1.3"): the sigma of a tail-dominated
/// quantity is counted in ln x, and so is its spread.
struct Estimate {
  bool log = false;  ///< median and spread of ln x
  std::size_t n = 0;
  double value = 0;   ///< the mean, or exp(median ln x)
  double spread = 0;  ///< the standard error of the mean, or the factor exp(spread of median ln x) (>= 1)
  /// "1.024 ± 0.004" or "1.4e+03 ×/÷ 1.3"
  std::string text() const;
  /// The statistic in words (tables, JSON).
  std::string statistic() const;
  /// How many standard deviations the estimate is from ref (in ln x when log).
  double sigmas_from(double ref) const;
  /// How many standard deviations two estimates of the same kind differ by.
  double sigmas_from(const Estimate& other) const;
  /// The standard error in the unit the sigma are counted in: spread, or ln(spread) when log.
  double standard_error() const;
  /// Degrees of freedom of the spread: n - 1 (the median's spread is given the same).
  double dof() const { return n > 1 ? static_cast<double>(n - 1) : 0.0; }
};
/// The Welch-Satterthwaite degrees of freedom of the difference of two estimates (NaN spreads: 0).
double welch_dof(const Estimate& a, const Estimate& b);
/// The degrees of freedom of the test of MD against DSMC: Welch-Satterthwaite's, but no more than those of the
/// side with fewer replicas (n - 1), so that a standard error from two replicas is never trusted further than
/// its one degree of freedom (with 2 MD replicas nothing short of the 1-dof critical value differs).
double md_vs_dsmc_dof(const Estimate& md, const Estimate& ds);

/// The collision rate of one run over Enskog's: the collisions per particle from tau = 0 to the last row divided
/// by the integral of (3/4) sqrt(T) d tau over the rows (trapezoid in ln tau of sqrt(T) tau, in tau on the first
/// interval). 1 for a gas that collides at the Enskog rate of its temperature with the Carnahan-Starling g(sigma)
/// the time unit tau contains (molecular chaos, Maxwellian velocities); NaN with fewer than two rows.
double enskog_rate_ratio(const std::vector<sim::Row>& rows);
/// The Estimate of per-replica values x (log: the values must be positive; others are dropped).
Estimate estimate(std::vector<double> x, bool log);

/// How many standard deviations x is from ref: |x - ref| / se (0 when both are equal, inf when se is 0).
double sigmas(double x, double ref, double se);

struct FigureContext {
  const PaperConfig& config;
  int replicas;
  std::filesystem::path dir;
  const PaperProgress& progress;
  bool plots;  ///< gnuplot runs
};

/// Figure k (1..10).
FigureResult compute_figure(int k, const FigureContext& ctx);

}  // namespace roughcool::compare::detail
