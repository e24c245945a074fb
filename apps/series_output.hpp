#pragma once
// Time series of the simulation commands (sim, dsmc): one replica's rows, or means and standard errors.
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/compare/run_cost.hpp"
#include "roughcool/sim/run.hpp"

namespace roughcool::app {

/// tau,T,R,collisions_per_particle for one replica; with more, the replica means and their standard errors
/// (and a "statistics" entry in meta).
Table series_table(const std::vector<sim::RunResult>& results, Provenance& meta);
/// One replica's rows.
Table replica_rows(const sim::RunResult& result);
/// What the simulation commands (sim, dsmc) set alike: the time series, the replicas and the output directory.
struct SeriesArgs {
  sim::SeriesOptions& run;
  std::uint64_t& seed;
  int& replicas;
  int& threads;
  bool& force;
  bool& json;
};
/// Adds --tau-max, --seed, --replicas, --threads, --out (whose help lists `files`), --snapshot-tau,
/// --points-per-decade, --tau-first, --force and --json; returns --force (sim's --resume excludes it).
CLI::Option* add_series_options(CLI::App& c, const SeriesArgs& a, const std::string& files);

/// A run shorter than the default first grid point starts its series at tau_max, unless --tau-first was given.
void fit_default_tau_first(const CommandArgs& given, sim::SeriesOptions& run);

/// Completes the engine's parameters of a sim or dsmc command from its options (N, material, cohesion, a default
/// first grid point that fits the run) and validates them, the replicas and the run options, once.
template <class EngineArgs>
void complete_and_validate(EngineArgs& o) {
  o.p.N = o.N;
  o.p.material = o.mat.get();
  o.p.cohesion.kappa = o.kappa;
  sim::validate_replicas(o.replicas, o.threads);
  validate(o.p);  // unqualified: found by argument-dependent lookup for either engine's parameters
  fit_default_tau_first(o, o.run);
  validate(o.run);
  // The run budget and the announced cost follow Eq. (18): friction makes nearly elastic spheres cool far faster
  // than Haff's law with eps.
  double R0 = 0.0;
  if constexpr (requires { o.p.R0; }) R0 = o.p.R0;
  o.run.cost = compare::cooling_collision_estimate(o.p.material, R0);
}

/// Refuses non-finite values (SolverFailure), writes the CSV atomically, and with json prints the summary.
/// The guard of a run's output directory (sim::RunDirectory); a directory in use by another run is refused with the
/// options that resolve it.
sim::RunDirectory open_run_directory(const std::string& dir, sim::DirectoryUse use);

void write_series(const Provenance& meta, const Table& t, const std::string& file, bool json);

/// Before a run expected to take more than a minute, one line on stderr: its collisions by `model`
/// (sim::estimated_run_collisions) and the time they take at `per_core_rate` collisions per second on each core
/// that runs a replica, so that a long run is no surprise.
/// The cores the replicas run on at once: min(replicas, threads), threads 0 meaning all cores.
int parallel_replicas(int replicas, int threads);
void announce_run_cost(std::string_view command, double collisions, std::string_view model, double per_core_rate,
                       int replicas, int threads);

}  // namespace roughcool::app
