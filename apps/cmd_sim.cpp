// roughcool sim: event-driven simulation of the paper's protocol (Sec. 3.2), see docs/sim.md.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "plot_output.hpp"
#include "series_output.hpp"
#include "roughcool/compare/analyze.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/shear_instability.hpp"

namespace roughcool::app {
namespace {

struct SimArgs : CommandArgs {
  MaterialOptions mat;
  sim::Params p;
  sim::RunOptions run;
  double kappa = 0;
  int replicas = 1;
  int threads = 0;
  bool json = false;
  bool force = false;
  std::size_t N = 3250;
  /// The reading of the paper's density the default packing fraction is (--paper-density): the diameter one, which
  /// the paper's figures support (docs/compare.md), as in report and paper.
  sim::PaperDensity paper_density = sim::PaperDensity::diameter;
  SimArgs() { p.phi = sim::paper_packing_fraction(paper_density); }
  PlotOptions plot;
};

// Progress bar with ETA on stderr, only when stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar() : enabled_(isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
  void operator()(double f) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(m_);
    const auto now = std::chrono::steady_clock::now();
    if (f < 1.0 && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - start_).count();
    // The rate is measured from the first report on: equilibration (before it) and the part of a resumed run
    // done earlier do not count.
    if (f0_ < 0) {
      f0_ = f;
      el0_ = el;
    }
    const int width = 40, full = static_cast<int>(std::clamp(f, 0.0, 1.0) * width);
    const std::string eta =
        f - f0_ > 1e-3 ? fmt::format("{:.0f}s", (el - el0_) * (1.0 - f) / (f - f0_)) : std::string("?");
    std::fprintf(stderr, "\r[%s%s] %5.1f%%  elapsed %.0fs  ETA %s ", std::string(full, '#').c_str(),
                 std::string(width - full, '.').c_str(), 100.0 * f, el, eta.c_str());
    if (f >= 1.0) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
  /// Ends the bar's line early, so that an error message starts on a line of its own.
  void interrupt() {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(m_);
    std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  double f0_ = -1, el0_ = 0;
  std::mutex m_;
  std::chrono::steady_clock::time_point start_, last_{};
};

// How one run ended, for its metadata.
void record_end(Provenance& m, const sim::RunResult& r) {
  m.set("stopped_by", std::string(enum_name(r.stopped_by)));
  if (r.stopped_by == sim::RunResult::StoppedBy::collapse)
    m.set("stopped_at_tau", r.stopped_at_tau).set("stop_message", r.stop_message);
}

// The simulation library writes checkpoints and snapshots as it runs (and, through on_checkpoint, the rows so far);
// the finished series are written by write_sim.
struct SimResult {
  std::vector<sim::SimRunResult> results;
  Provenance meta;
  std::exception_ptr collapse;  ///< rethrown after the files are written (exit 1, its one message on stderr)
  std::string collapse_message;
};

SimResult run_sim(const SimArgs& args) {
  SimArgs o = args;
  if (o.was_given("--phi") && o.was_given("--paper-density"))
    throw InputError("--phi and --paper-density both set the packing fraction: give one of them");
  if (o.was_given("--paper-density")) o.p.phi = sim::paper_packing_fraction(o.paper_density);
  complete_and_validate(o);
  o.plot.check();
  sim::RunDirectory out_dir = open_run_directory(o.run.dir, o.run.resume ? sim::DirectoryUse::resume
                                                            : o.force    ? sim::DirectoryUse::replace
                                                                         : sim::DirectoryUse::fresh);
  create_output_directory(o.run.dir);

  Provenance meta = sim::run_provenance(o.p, o.run);
  meta.set("replicas", o.replicas);
  record(meta, box_shear_stability(o.p.material, o.p.N, o.p.phi));  // L / L_c of the shear instability
  // At every checkpoint the rows so far are written too, so that a killed run leaves its series up to the last
  // checkpoint on disk (the finished run replaces the file).
  o.run.on_checkpoint = [&meta, &o](const sim::Params& p, const std::vector<sim::Row>& rows) {
    Provenance m = meta;
    m.set("stopped_by", "still running: the rows up to the last checkpoint (resume with --resume)");
    sim::RunResult r;
    r.rows = rows;
    const std::filesystem::path dir(o.run.dir);
    if (o.replicas == 1) {
      write_series(m, series_table({r}, m), (dir / "timeseries.csv").string(), false);
    } else {
      const auto k = p.stream - o.p.stream;
      m.set("stream", k);
      write_table(m, replica_rows(r), false, (dir / fmt::format("replica_{:03d}", k) / "timeseries.csv").string());
    }
  };

  if (!o.run.resume)
    announce_run_cost("sim", sim::estimated_run_collisions(o.p.N, o.run.cost, o.run.tau_max, o.replicas, o.p.equilibration),
                      o.run.cost.model, single_core_collision_rate(false, o.p.N), o.replicas, o.threads);
  ProgressBar bar;
  std::vector<sim::SimRunResult> results;
  // A collapse still writes every row measured before it; the exception is rethrown after the files are written
  // (exit 1, its one message on stderr).
  std::exception_ptr collapse;
  std::string collapse_message;
  try {
    results = sim::run_replicas(o.p, o.run, o.replicas, o.threads, [&](double f) { bar(f); });
  } catch (const sim::RunCollapsed& e) {
    results = e.results();
    collapse = std::current_exception();
    collapse_message = e.what();
    bar.interrupt();
  }
  out_dir.keep();

  std::uint64_t coll = 0, tce = 0;
  for (const auto& r : results) {
    coll += r.collisions;
    tce += r.tc_elastic;
  }
  meta.set("collisions", coll).set("tc_elastic_collisions", tce);
  return {results, meta, collapse, collapse_message};
}

// T about the local flow at every snapshot of the run directory, coarse-grained as `roughcool analyze` does it (its
// default grid): the temperature the homogeneous theory describes, with a shear or vortex flow not counted as heat.
void write_local_temperature(const Provenance& run_meta, const SimArgs& o) {
  namespace fs = std::filesystem;
  const compare::AnalyzeOptions opts;
  Table t{{"replica", "tau", "T", "T_local", "flow_energy_fraction", "homogeneous"}, {}};
  for (int k = 0; k < o.replicas; ++k) {
    const fs::path dir = o.replicas == 1 ? fs::path(o.run.dir) : fs::path(o.run.dir) / fmt::format("replica_{:03d}", k);
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n.starts_with("snapshot_") && n.ends_with(".h5")) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());  // snapshot_KKK_...: in the order of tau
    for (const std::string& f : files) {
      const sim::Snapshot s = sim::read_snapshot(f);
      const compare::SnapshotAnalysis a = compare::analyze_snapshot(s, opts, f);
      if (!a.spatial) continue;
      t.rows.push_back({static_cast<double>(k), s.tau, s.T_tr, s.T_tr * a.spatial->local_temperature_ratio,
                        a.spatial->flow_energy_fraction, a.spatial->homogeneous ? 1.0 : 0.0});
    }
  }
  if (t.rows.empty()) return;
  Provenance m = run_meta;
  m.set("content", "T about the local flow at each snapshot")
      .set("grid", opts.grid)
      .set("T_local_definition",
           fmt::format("T_tr/T_tr(0) about the mean velocity of each of {0}^3 cells (degrees of freedom of the cell "
                       "means removed), as roughcool analyze --grid {0} (local_temperature_ratio times T)",
                       opts.grid))
      .set("homogeneous_definition", "1 if roughcool analyze calls the snapshot homogeneous (docs/analyze.md)");
  write_table(m, t, false, (fs::path(o.run.dir) / "local_temperature.csv").string());
}

void write_sim_files(const SimResult& result, const SimArgs& o) {
  const auto& [results, run_meta, collapse, collapse_message] = result;
  Provenance meta = run_meta;
  if (o.replicas > 1)
    for (int k = 0; k < o.replicas; ++k) {
      Provenance mk = meta;
      const sim::SimRunResult& r = results[static_cast<std::size_t>(k)];
      mk.set("stream", k).set("collisions", r.collisions).set("tc_elastic_collisions", r.tc_elastic);
      record_end(mk, r);
      write_table(mk, replica_rows(r), false,
                  (std::filesystem::path(o.run.dir) / fmt::format("replica_{:03d}", k) / "timeseries.csv").string());
    }
  if (o.replicas == 1) {
    record_end(meta, results[0]);
  } else if (collapse) {
    // The means stay means over all M replicas: they end at the last grid point every replica reached.
    nlohmann::ordered_json which = nlohmann::ordered_json::array();
    for (int k = 0; k < o.replicas; ++k)
      if (results[static_cast<std::size_t>(k)].stopped_by == sim::RunResult::StoppedBy::collapse) which.push_back(k);
    meta.set("stopped_by", std::string(enum_name(sim::RunResult::StoppedBy::collapse)))
        .set("collapsed_replicas", which)
        .set("stop_message", collapse_message)
        .set("means_over", "all replicas, at the grid points every replica reached (each replica's own rows: "
                           "replica_k/timeseries.csv)");
  } else {
    meta.set("stopped_by", std::string(enum_name(sim::RunResult::StoppedBy::tau_max)));
  }
  const Table t = series_table({results.begin(), results.end()}, meta);
  write_series(meta, t, (std::filesystem::path(o.run.dir) / "timeseries.csv").string(), o.json);
  write_local_temperature(meta, o);
  o.plot.draw(series_plot(t, meta, o.mat.get(), o.kappa == 0 && o.p.tc == 0, "event-driven MD"));
}

void write_sim(const SimResult& result, const SimArgs& o) {
  try {
    write_sim_files(result, o);
  } catch (const InputError& e) {
    // The run is done and its checkpoint holds it: a resume writes the files without running again.
    if (!o.run.checkpoints) throw;
    throw InputError(fmt::format("{}; the finished run's checkpoint stays in {}: once that is fixed, the same command "
                                 "with --resume writes the files without running again",
                                 e.what(), o.run.dir));
  }
  if (result.collapse) std::rethrow_exception(result.collapse);
}

void add_sim_options(CLI::App& cmd, SimArgs& args) {
  CLI::App* c = &cmd;
  SimArgs* o = &args;
  o->mat.add_to(*c);
  c->add_option("--N", o->N, "number of spheres (>= 2; the box must be at least 5 diameters wide: N >= 25 at phi = 0.101)")
      ->transform(count_in_range("N", 2))
      ->capture_default_str();
  c->add_option("--phi", o->p.phi,
                "volume fraction N (pi/6) a^3 / L^3, in [1e-4, lattice limit] (simple-cubic lattice start); the "
                "default 0.012625 is the paper's rho = 0.101 read with a the diameter (--paper-density diameter)")
      ->capture_default_str();
  add_enum_option(*c, "--paper-density", o->paper_density,
                  "the packing fraction of a reading of the paper's rho = 0.101 instead of --phi: diameter (a the "
                  "diameter, as the paper defines it: phi = 0.012625, the default) or radius (phi = 0.101); every "
                  "output records phi and phi_reading");
  c->add_option("--cohesion", o->kappa,
                "cohesion kappa of Eq. (31) in units of sqrt(T_tr(0))^(6/5) (velocities in units of the thermal "
                "speed at the switch); 0 = plain Coulomb friction")
      ->capture_default_str();
  c->add_option("--tc", o->p.tc,
                "t_c model duration in units of tau: a collision involving a sphere that collided less than t_c "
                "ago is elastic and smooth (eps = 1, beta = -1); in [0, inf), 0 = off")
      ->capture_default_str();
  c->add_flag("--check", o->run.check,
              "check invariants (no overlaps, momentum, energy bookkeeping) at every synchronisation point");
  c->add_option("--equilibration", o->p.equilibration,
                fmt::format("collisions per particle as elastic smooth spheres before the switch, in [0, {:g}]",
                            sim::sim_max_equilibration))
      ->capture_default_str();
  c->add_option("--epoch", o->p.epoch,
                "collisions per particle between synchronisation points (rescaling, checks, checkpoints), in [1, inf)")
      ->capture_default_str();
  c->add_option("--collapse-ratio", o->p.collapse_ratio,
                "stop as inelastic collapse when the collision rate exceeds this multiple of Enskog's, in (1, inf]")
      ->capture_default_str();
  c->add_option("--checkpoint-every", o->run.checkpoint_seconds,
                "seconds of wall time between checkpoints, in [0, inf) (0 = at every synchronisation point)")
      ->capture_default_str();
  CLI::Option* force = add_series_options(*c, {o->run, o->p.seed, o->replicas, o->threads, o->force, o->json},
                                          "timeseries.csv, local_temperature.csv, checkpoint.bin, snapshots");
  c->add_flag("--resume", o->run.resume,
              "continue from OUT/checkpoint.bin (bit-identical to an uninterrupted run); --tau-max at least that of "
              "the run that wrote it")
      ->excludes(force);
  o->plot.add_to(*c, "T, R and R/T against tau (log-log), with Eq. (18) from the first row and the ratio to it");
  add_enum_option(*c, "--queue", o->p.queue, "event queue: calendar (O(1), default) or heap (binary heap, for comparison)");
}

const RegisterCommand reg = command<SimArgs, SimResult>(
    "sim",
    "event-driven simulation of a freely cooling gas of rough spheres (paper protocol, Sec. 3.2): lattice start, "
    "equilibration as elastic smooth spheres, switch to (eps, mu, beta0), time series of T and R",
    add_sim_options, run_sim, write_sim);

}  // namespace
}  // namespace roughcool::app
