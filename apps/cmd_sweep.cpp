// roughcool sweep: a table over many materials (a materials file or a grid), serially or under MPI, see docs/sweep.md.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string_view>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "sweep_mpi.hpp"
#include "roughcool/compare/run_cost.hpp"
#include "roughcool/compare/sweep.hpp"
#include "roughcool/sim/dsmc.hpp"
#include "roughcool/sim/protocol.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {
namespace {

using compare::SweepEngine;

struct SweepArgs : CommandArgs {
  std::string materials;
  std::vector<std::string> grid;
  MaterialOptions base;  ///< the parameters a grid does not vary
  compare::SweepConfig config;
  std::size_t max_tasks = 0;
};

struct SweepResult {
  std::shared_ptr<compare::Sweep> sweep;
  TaskRun run;
  std::size_t done = 0;
};

// Options that belong to one engine only: given with another, they would be ignored.
void refuse_options_of_other_engines(const SweepArgs& a) {
  const SweepEngine e = a.config.engine;
  struct Only {
    const char* flag;
    bool theory, dsmc, sim;
  };
  for (const Only o : {Only{"--replicas", false, true, true}, Only{"--seed", false, true, true},
                       Only{"--N", false, true, true}, Only{"--tau-max", false, true, true},
                       Only{"--growth-threshold", false, true, true}, Only{"--R0", false, true, false},
                       Only{"--epoch", false, true, false}, Only{"--phi", false, false, true},
                       Only{"--tc", false, false, true}}) {
    const bool used = e == SweepEngine::theory ? o.theory : e == SweepEngine::dsmc ? o.dsmc : o.sim;
    if (a.was_given(o.flag) && !used)
      throw InputError(fmt::format("{} is not an option of --engine {}", o.flag, enum_name(e)));
  }
}

std::vector<compare::SweepPoint> sweep_points(const SweepArgs& a) {
  if (!a.materials.empty()) return compare::read_materials(a.materials);
  if (a.grid.empty()) throw InputError("sweep needs its points: --materials FILE or --grid AXIS ...");
  try {
    std::vector<compare::GridAxis> axes;
    for (const auto& g : a.grid) axes.push_back(compare::parse_grid_axis(g));
    // The parameters not on the grid are the material options; a grid axis replaces its option.
    for (const auto& ax : axes) {
      const std::string flag = ax.parameter == "beta_min" ? "--beta-min" : "--" + ax.parameter;
      if (a.was_given(flag)) throw InputError(fmt::format("{} is also a --grid axis ('{}'): give one of them", flag, ax.text));
    }
    return compare::grid_points(axes, a.base.m);
  } catch (const compare::GridError& e) {
    throw InputError(e.axis().empty() ? fmt::format("--grid: {}", e.reason())
                                      : fmt::format("--grid '{}': {}", e.axis(), e.reason()));
  }
}

// One line per finished task on stderr, at most one a second (and the last).
class TaskLog {
 public:
  explicit TaskLog(const compare::Sweep& s) : s_(s), last_(std::chrono::steady_clock::now() - std::chrono::hours(1)) {}
  void operator()(std::size_t done, std::size_t todo, std::size_t task) {
    const auto now = std::chrono::steady_clock::now();
    if (done < todo && now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    const auto& p = s_.points()[s_.point_of(task)];
    std::fprintf(stderr, "sweep: %zu/%zu tasks done (last: point '%s', replica %d)\n", done, todo, p.name.c_str(),
                 s_.replica_of(task));
    std::fflush(stderr);
  }

 private:
  const compare::Sweep& s_;
  std::chrono::steady_clock::time_point last_;
};

SweepResult run_sweep(const SweepArgs& a) {
  refuse_options_of_other_engines(a);
  SweepResult r;
  r.sweep = std::make_shared<compare::Sweep>(a.config, sweep_points(a));
  const compare::Sweep& s = *r.sweep;
  if (a.config.engine != compare::SweepEngine::theory) {
    // The work of all points by Eq. (18), at the single-core rates of the engines (docs/benchmarks.md).
    double collisions = 0;
    for (const auto& p : s.points())
      collisions += sim::estimated_run_collisions(
          a.config.N, compare::cooling_collision_estimate(p.material, a.config.engine == compare::SweepEngine::dsmc ? a.config.R0 : 0.0),
          a.config.tau_max, s.replicas());
    const bool dsmc = a.config.engine == compare::SweepEngine::dsmc;
    const double rate = single_core_collision_rate(dsmc, a.config.N);
    announce_long_work("sweep",
                       fmt::format("about {:.2g} collisions in all (by Eq. (18)), at {:.1g} collisions per second on "
                                   "one core (less with more processes)",
                                   collisions, rate),
                       collisions / rate);
  }
  TaskLog log(s);
  r.run = run_tasks(s, a.max_tasks, [&log](std::size_t d, std::size_t t, std::size_t k) { log(d, t, k); });
  if (!r.run.recorder) return r;
  r.done = s.done();
  if (r.done == s.tasks()) s.finish();
  return r;
}

void write_sweep(const SweepResult& r, const SweepArgs& a) {
  if (!r.run.recorder) return;
  const compare::Sweep& s = *r.sweep;
  const std::string& dir = a.config.out_dir;
  if (r.done < s.tasks()) {
    write_stdout(fmt::format("sweep incomplete: {} of {} tasks done in {}; run the same command again to continue\n",
                             r.done, s.tasks(), dir));
    return;
  }
  write_stdout(fmt::format("sweep: {} points x {} replicas, {} tasks run now ({} process{}); wrote {}/results.csv{}\n",
                           s.points().size(), s.replicas(), r.run.ran, r.run.processes, r.run.processes > 1 ? "es" : "",
                           dir, a.config.plot ? fmt::format(" and {}/phase_diagram.gp", dir) : std::string()));
}

void add_sweep_options(CLI::App& c, SweepArgs& a) {
  CLI::Option* materials =
      c.add_option("--materials", a.materials,
                   "CSV file of materials, header name,eps,mu,beta0[,q,beta_min] (any order), one material a line");
  CLI::Option* grid =
      c.add_option("--grid", a.grid,
                   "grid axes PARAMETER=LO:HI:N (N evenly spaced values, ends included) or PARAMETER=V1,V2,...; "
                   "PARAMETER in eps, mu, beta0, q, beta_min (or beta-min); several axes make their product (the first varies "
                   "slowest); the other parameters from the material options")
          ->type_name("AXIS ...");
  materials->excludes(grid);
  grid->excludes(materials);
  a.base.add_to(c);
  for (const char* flag : {"--eps", "--mu", "--beta0", "--beta-min", "--q"}) c.get_option(flag)->excludes(materials);
  add_enum_option(c, "--engine", a.config.engine,
                  "theory: phase, mu1, mu2, x_fold, stationary ratios and their stability, critical ratio; dsmc: "
                  "DSMC of the homogeneous Boltzmann-Enskog equation; sim: event-driven simulation (paper's protocol)");
  c.add_option("--replicas", a.config.replicas,
               "dsmc, sim: independent replicas per point, at most " + std::to_string(sim::max_replicas))
      ->transform(count_in_range("replicas", 1, sim::max_replicas))
      ->capture_default_str();
  c.add_option("--seed", a.config.seed, "dsmc, sim: random seed; point p, replica r uses stream id p * 16384 + r")
      ->transform(seed_value())
      ->capture_default_str();
  c.add_option("--N", a.config.N, "dsmc, sim: particles per replica")
      ->transform(count_in_range("N", 2))
      ->capture_default_str();
  c.add_option("--tau-max", a.config.tau_max,
               "dsmc, sim: late time tau at which T, R and the diagnostics are measured, in (0, 1e12]")
      ->capture_default_str();
  c.add_option("--R0", a.config.R0, fmt::format("dsmc: initial T_rot/T_tr (Maxwellian spins), in [0, {:g}]", sim::dsmc_max_R0))->capture_default_str();
  c.add_option("--epoch", a.config.epoch, "dsmc: collisions per particle between rescalings, in [0.01, 1e6]")->capture_default_str();
  c.add_option("--phi", a.config.phi, "sim: volume fraction, in [1e-4, lattice limit for N]")->capture_default_str();
  c.add_option("--tc", a.config.tc, "sim: t_c model duration in units of tau, in [0, inf) (0 = off)")->capture_default_str();
  c.add_option("--growth-threshold", a.config.growth_threshold,
               "dsmc, sim: R/T counts as growing when d log10(R/T) / d log10(tau) from tau-max/10 to tau-max "
               "exceeds this, in (0, 10)")
      ->capture_default_str();
  c.add_option("--out", a.config.out_dir,
               "output directory: sweep.txt, tasks/ (one file per finished task), results.csv; running the same "
               "command again resumes")
      ->required();
  c.add_option("--max-tasks", a.max_tasks, "run at most this many of the unfinished tasks, then stop (0 = all)")
      ->transform(count_in_range("max-tasks", 0))
      ->capture_default_str();
  c.add_flag("--force", a.config.force, "start afresh when OUT holds a different sweep (otherwise refused)");
  c.add_flag("--plot", a.config.plot,
             "also draw the phase diagram in the (eps, mu) plane at the points' one beta0 and q, with the theory's "
             "mu1 and mu2 (phase_diagram.gp, phase_diagram.png with gnuplot)");
}

const RegisterCommand reg = command<SweepArgs, SweepResult>(
    "sweep",
    "A table over many materials (--materials FILE or --grid): per point the theory's phase, mu1, mu2 and "
    "stationary ratios, or late-time T, R, R/T and Gaussian-breakdown diagnostics from DSMC or the event-driven "
    "simulation, with replica means and standard errors. Runs serially or under MPI (mpirun -n K roughcool "
    "sweep ...) with the same OUT/results.csv; a killed sweep resumes where it stopped.",
    add_sweep_options, run_sweep, write_sweep);

}  // namespace
}  // namespace roughcool::app
