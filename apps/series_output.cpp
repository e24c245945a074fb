#include "series_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include <fmt/format.h>

#include "roughcool/theory/error.hpp"

namespace roughcool::app {

Table replica_rows(const sim::RunResult& result) {
  Table t;
  t.columns = {"tau", "T", "R", "collisions_per_particle"};
  for (const auto& r : result.rows) t.rows.push_back({r.tau, r.T, r.R, r.collisions_per_particle});
  return t;
}

Table series_table(const std::vector<sim::RunResult>& results, Provenance& meta) {
  if (results.size() == 1) return replica_rows(results[0]);
  Table t;
  t.columns = {"tau", "T", "T_se", "R", "R_se", "collisions_per_particle", "collisions_per_particle_se"};
  t.rows = sim::replica_means(results);
  meta.set("statistics", "mean over replicas and standard error (sample sd / sqrt(M))");
  return t;
}

CLI::Option* add_series_options(CLI::App& c, const SeriesArgs& a, const std::string& files) {
  c.add_option("--tau-max", a.run.tau_max, fmt::format("end of the run in tau = nu sqrt(T_tr(0)) t, in (0, {:g}], and within about {:g} collisions "
                          "(all replicas; docs/sim.md)", sim::sim_max_tau, sim::max_run_collisions))
      ->required();
  c.add_option("--seed", a.seed, "random seed (replica k uses stream id k)")
      ->transform(seed_value())
      ->capture_default_str();
  c.add_option("--replicas", a.replicas,
               "independent replicas (stream ids 0..M-1), at most " + std::to_string(sim::max_replicas) +
                   "; M > 1 writes means and standard errors")
      ->transform(count_in_range("replicas", 1, sim::max_replicas))
      ->capture_default_str();
  c.add_option("--threads", a.threads, "threads for replicas (0 = all cores); results do not depend on it")
      ->transform(count_in_range("threads", 0, sim::max_threads))
      ->capture_default_str();
  c.add_option("--out", a.run.dir, "output directory (" + files + ")")->required();
  c.add_option("--snapshot-tau", a.run.snapshot_tau,
               "write all (v, omega) at these tau values (HDF5 snapshots, docs/snapshots.md)")
      ->delimiter(',');
  c.add_option("--points-per-decade", a.run.points_per_decade, "time-series points per decade of tau")
      ->transform(count_in_range("points-per-decade", 1, sim::max_points_per_decade))
      ->capture_default_str();
  c.add_option("--tau-first", a.run.tau_first, "first nonzero tau of the time series, in (0, tau-max]")->capture_default_str();
  c.add_flag("--json", a.json, "also print one JSON object on stdout: metadata, the last row, the file written");
  return c.add_flag("--force", a.force,
                    "replace the files of another run in OUT (otherwise such a directory is refused)");
}

void fit_default_tau_first(const CommandArgs& given, sim::SeriesOptions& run) {
  if (!given.was_given("--tau-first") && run.tau_max > 0.0 && run.tau_first > run.tau_max) run.tau_first = run.tau_max;
}

void write_series(const Provenance& meta, const Table& t, const std::string& file, bool json) {
  for (const auto& row : t.rows)
    for (double x : row)
      if (!std::isfinite(x)) throw SolverFailure("non-finite value in the time series");
  write_table(meta, t, false, file);
  if (json) print_table_summary(meta, t, file);
}

sim::RunDirectory open_run_directory(const std::string& dir, sim::DirectoryUse use) {
  return sim::RunDirectory(dir, use);  // a DirectoryInUse names the options that deal with it in main()
}

int parallel_replicas(int replicas, int threads) {
  const int cores = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, std::min(replicas, cores));
}

void announce_run_cost(std::string_view command, double collisions, std::string_view model, double per_core_rate,
                       int replicas, int threads) {
  const int parallel = parallel_replicas(replicas, threads);
  const double seconds = collisions / (per_core_rate * parallel);
  // Beyond the budget the library refuses the run (check_run_cost), with the longest run within it.
  if (collisions > sim::max_run_collisions) return;
  const std::string cores_text = parallel == 1 ? std::string("on one core") : fmt::format("on each of {} cores", parallel);
  announce_long_work(command,
                     fmt::format("about {:.2g} collisions in all (by {}), at {:.1g} collisions per second {}", collisions,
                                 model, per_core_rate, cores_text),
                     seconds);
}

}  // namespace roughcool::app
