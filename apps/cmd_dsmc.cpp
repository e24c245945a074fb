// roughcool dsmc: DSMC of the homogeneous Boltzmann-Enskog equation of rough spheres, see docs/dsmc.md.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "plot_output.hpp"
#include "series_output.hpp"
#include "roughcool/sim/dsmc.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {
namespace {

struct DsmcArgs : CommandArgs {
  MaterialOptions mat;
  sim::DsmcParams p;
  sim::SeriesOptions run;
  double kappa = 0;
  int replicas = 1;
  bool json = false;
  bool force = false;
  int threads = 0;
  std::size_t N = 20000;
  PlotOptions plot;
};

// The simulation library writes the snapshots as it runs; the series is written by write_dsmc.
struct DsmcResult {
  TableResult series;
  std::string file;  ///< OUT/series.csv
};

DsmcResult run_dsmc_cmd(const DsmcArgs& args) {
  DsmcArgs o = args;
  complete_and_validate(o);
  o.plot.check();
  sim::RunDirectory out_dir = open_run_directory(o.run.dir, o.force ? sim::DirectoryUse::replace
                                                                    : sim::DirectoryUse::fresh);
  create_output_directory(o.run.dir);

  announce_run_cost("dsmc", sim::estimated_run_collisions(o.p.N, o.run.cost, o.run.tau_max, o.replicas), o.run.cost.model,
                    single_core_collision_rate(true, o.p.N), o.replicas, o.threads);
  const auto results = sim::run_dsmc_replicas(o.p, o.run, o.replicas, o.threads);
  out_dir.keep();

  Provenance meta = sim::dsmc_provenance(o.p, o.run);
  meta.set("replicas", o.replicas);
  std::uint64_t coll = 0;
  for (const auto& r : results) coll += r.collisions;
  meta.set("collisions", coll);

  const Table t = series_table(results, meta);
  return {{t, meta}, (std::filesystem::path(o.run.dir) / "series.csv").string()};
}

void write_dsmc(const DsmcResult& r, const DsmcArgs& a) {
  write_series(r.series.meta, r.series.table, r.file, a.json);
  a.plot.draw(series_plot(r.series.table, r.series.meta, a.mat.get(), a.kappa == 0, "DSMC"));
}

void add_dsmc_options(CLI::App& cmd, DsmcArgs& args) {
  CLI::App* c = &cmd;
  DsmcArgs* o = &args;
  o->mat.add_to(*c);
  c->add_option("--N", o->N, "number of simulated particles (>= 3: two spheres alone keep their spin difference); "
                "statistical errors scale as 1/sqrt(N)")
      ->transform(count_in_range("N", 3))
      ->capture_default_str();
  c->add_option("--R0", o->p.R0, fmt::format("initial rotational temperature T_rot(0)/T_tr(0) (Maxwellian spins), in [0, {:g}]: the spin heats T, "
                            "and the collisions per unit tau grow like sqrt(T) with it",
                            sim::dsmc_max_R0))
      ->capture_default_str();
  c->add_option("--cohesion", o->kappa,
                "cohesion kappa of Eq. (31) in units of sqrt(T_tr(0))^(6/5); 0 = plain Coulomb friction")
      ->capture_default_str();
  c->add_option("--epoch", o->p.epoch, "collisions per particle between velocity rescalings, in [0.01, 1e6]")->capture_default_str();
  add_enum_option(*c, "--pairing", o->p.pairing,
                  "candidate pairs: uniform (over all particles, default) or grouped (within random groups that fit "
                  "the cache, re-drawn every --regroup collisions per particle: faster for N >= 1e5, docs/dsmc.md)");
  c->add_option("--group", o->p.group,
                fmt::format("grouped pairing: mean particles per group, in [{:g}, {:g}]", sim::dsmc_min_group,
                            sim::dsmc_max_group))
      ->capture_default_str();
  c->add_option("--regroup", o->p.regroup,
                fmt::format("grouped pairing: collisions per particle between re-draws of the groups, in [{:g}, {:g}]",
                            sim::dsmc_min_regroup, sim::dsmc_max_regroup))
      ->capture_default_str();
  o->plot.add_to(*c, "T, R and R/T against tau (log-log), with Eq. (18) from the first row and the ratio to it");
  add_series_options(*c, {o->run, o->p.seed, o->replicas, o->threads, o->force, o->json}, "series.csv, snapshots");
}

const RegisterCommand reg = command<DsmcArgs, DsmcResult>(
    "dsmc",
    "direct simulation Monte Carlo of the spatially homogeneous Boltzmann-Enskog equation of rough spheres: free "
    "cooling from a Maxwellian without positions (no clustering, exact molecular chaos, non-Gaussian velocities "
    "allowed); writes OUT/series.csv",
    add_dsmc_options, run_dsmc_cmd, write_dsmc);

}  // namespace
}  // namespace roughcool::app
