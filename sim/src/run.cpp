#include "roughcool/sim/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>

#include "byte_codec.hpp"
#include "roughcool/sim/snapshot.hpp"

namespace roughcool::sim {

void validate(const RunOptions& o) {
  validate(static_cast<const SeriesOptions&>(o));
  if (o.tau_max > sim_max_tau)
    throw InvalidParameter("tau-max", fmt::format("(0, {:g}] for the event-driven simulation", sim_max_tau), o.tau_max);
  if (!(o.checkpoint_seconds >= 0.0)) throw InvalidParameter("checkpoint-every", "[0, inf) seconds", o.checkpoint_seconds);
  // Found before the work rather than at the first checkpoint, after it.
  const std::filesystem::path ckpt = std::filesystem::path(o.dir) / "checkpoint.bin";
  if (std::error_code ec; !o.dir.empty() && o.checkpoints && std::filesystem::is_directory(ckpt, ec))
    throw InputError(fmt::format("cannot write checkpoint '{}': it is a directory", ckpt.string()));
}

Provenance run_provenance(const Params& p, const RunOptions& o) {
  Provenance meta = snapshot_provenance("sim", event_driven_model,
                                        fmt::format("event-driven MD: cell lists with crossing events, {} queue, lazy "
                                                    "updates, velocity rescaling; paper protocol Sec. 3.2",
                                                    enum_name(p.queue)),
                                        p.material, p.cohesion);
  meta.set("N", p.N)
      .set("phi", p.phi)
      .set("phi_reading", describe_packing_fraction(p.phi))
      .set("tc", p.tc)
      .set("tc_fallback", "eps = 1, beta = -1 (elastic smooth)")
      .set("equilibration_collisions_per_particle", p.equilibration)
      .set("epoch_collisions_per_particle", p.epoch)
      .set("collapse_ratio", p.collapse_ratio)
      .set("queue", std::string(enum_name(p.queue)));
  return record_series(meta, o, p.seed, p.stream,
                       "tau = nu sqrt(T_tr(0)) t, nu = (16/3) sqrt(pi/m) a^2 n g(a), g(a) = (1-phi/2)/(1-phi)^3; "
                       "T_tr(0) measured at the switch after equilibration");
}

namespace {


constexpr std::string_view ckpt_magic = "RCSIMCKP";
constexpr std::uint32_t ckpt_version = 3;  // 2: each sphere's last partner; 3: the writer's tau_max

using detail::get;
using detail::put;

// Everything that must agree between the run that wrote a checkpoint and the one resuming it (not tau_max).
std::vector<std::pair<const char*, double>> identity(const Params& p) {
  std::vector<std::pair<const char*, double>> v = {
      {"N", static_cast<double>(p.N)}, {"phi", p.phi}, {"eps", p.material.eps}, {"mu", p.material.mu},
      {"beta0", p.material.beta0}, {"beta-min", p.material.beta_min}, {"q", p.material.q},
      {"cohesion", p.cohesion.kappa}, {"tc", p.tc}, {"equilibration", p.equilibration}, {"epoch", p.epoch},
      {"collapse-ratio", p.collapse_ratio}, {"seed", static_cast<double>(p.seed)},
      {"stream", static_cast<double>(p.stream)}, {"queue", static_cast<double>(static_cast<int>(p.queue))}};
  return v;
}
// The writer's time grid, stored after the identity; a resumed run's grid need only agree where there are rows
// (detail::resume_stop), so that a run shorter than the default first grid point can be extended with defaults.
std::array<double, 2> grid_identity(const RunOptions& o) {
  return {static_cast<double>(o.points_per_decade), o.tau_first};
}

// The protocol's state in front of the engine state: the run's identity, the next stop and the rows so far.
void checkpoint_header(std::string& payload, const Params& p, const RunOptions& o, std::size_t next_stop,
                       const std::vector<Row>& rows) {
  put<std::uint64_t>(payload, p.seed);  // exact integer copies (doubles above 2^53 would be lossy)
  put<std::uint64_t>(payload, p.stream);
  for (const auto& [name, value] : identity(p)) put(payload, value);
  for (const double value : grid_identity(o)) put(payload, value);
  put(payload, o.tau_max);
  put<std::uint64_t>(payload, next_stop);
  put<std::uint64_t>(payload, rows.size());
  for (const auto& r : rows) put(payload, r);
}

Simulation decode_checkpoint(const std::string& path, const Params& p, const RunOptions& o, std::vector<Row>& rows) {
  const std::string payload = detail::read_checkpoint(path, ckpt_magic, ckpt_version);
  const auto bad = [&](const std::string& why) { return InputError(fmt::format("checkpoint '{}' {}", path, why)); };
  std::size_t pos = 0;
  const auto seed = get<std::uint64_t>(payload, pos);
  if (seed != p.seed) throw bad(fmt::format("was written with seed = {}, not {}: resume with seed = {}", seed, p.seed, seed));
  if (get<std::uint64_t>(payload, pos) != p.stream) throw bad("was written for a different replica");
  for (const auto& [name, value] : identity(p)) {
    const double stored = get<double>(payload, pos);
    // The queue is stored as its enum's number: said by name. (Clang 14 cannot capture a structured binding.)
    const std::string_view key = name;
    const auto shown = [key](double v) {
      const bool queue = key == "queue" && v >= 0.0 && v <= 255.0 && v == std::floor(v);
      return queue ? std::string(enum_name(static_cast<QueueKind>(static_cast<int>(v)))) : fmt::format("{}", v);
    };
    if (!(stored == value || (std::isnan(stored) && std::isnan(value))))
      throw bad(fmt::format("was written with {} = {}, not {}: resume with {} = {}", name, shown(stored), shown(value),
                            name, shown(stored)));
  }
  for (std::size_t i = 0; i < grid_identity(o).size(); ++i) get<double>(payload, pos);
  // Resuming continues or extends the run that wrote the checkpoint: a shorter one would replace its time series
  // by fewer rows.
  const double written_tau_max = get<double>(payload, pos);
  if (o.tau_max < written_tau_max)
    throw InvalidParameter("tau-max",
                           fmt::format(">= {} (resuming the run to tau = {} in '{}')", written_tau_max,
                                       written_tau_max, o.dir),
                           o.tau_max);
  get<std::uint64_t>(payload, pos);  // the next stop: recomputed from the state's tau (detail::resume_stop)
  const auto n = get<std::uint64_t>(payload, pos);
  if (n > payload.size() / sizeof(Row)) throw bad("is corrupt");
  rows.resize(n);
  for (auto& r : rows) r = get<Row>(payload, pos);
  Simulation sim = Simulation::load_state(p, payload, pos);
  if (pos != payload.size()) throw bad("is corrupt (trailing data)");
  return sim;
}

void check_or_throw(const Simulation& sim) {
  const InvariantReport r = sim.check_invariants();
  if (!r.ok()) throw SolverFailure(fmt::format("invariant check failed at tau = {:.6g}: {}", sim.tau(), r.problems[0]));
}

}  // namespace

SimRunResult run(const Params& params, const RunOptions& opts, const Progress& progress) {
  validate(params);
  validate(opts);
  const std::string ckpt = opts.dir.empty() ? std::string() : (std::filesystem::path(opts.dir) / "checkpoint.bin").string();

  SimRunResult res;
  std::vector<Row> rows;
  std::size_t first_stop = 0;
  std::optional<Simulation> simo;
  if (opts.resume) {
    if (ckpt.empty()) throw InputError("resuming needs an output directory holding checkpoint.bin");
    simo.emplace(decode_checkpoint(ckpt, params, opts, rows));
    // A checkpoint written during the equilibration resumes it (it has no tau and no rows yet).
    if (simo->switched()) {
      if (simo->tau() > opts.tau_max)
        throw InvalidParameter("tau-max", fmt::format("> {} (the checkpoint's tau)", simo->tau()), opts.tau_max);
      first_stop = detail::resume_stop(detail::stop_points(opts), simo->tau(), rows, ckpt);
    } else if (!rows.empty()) {
      throw InputError(fmt::format("checkpoint '{}' is corrupt (rows before the switch)", ckpt));
    }
    res.resumed = true;
    res.resumed_from_tau = simo->switched() ? simo->tau() : 0.0;
  } else {
    simo.emplace(params);
  }
  Simulation& sim = *simo;

  detail::CheckpointPlan plan;
  plan.path = ckpt;
  plan.magic = ckpt_magic;
  plan.version = ckpt_version;
  plan.seconds = opts.checkpoint_seconds;
  plan.header = [&](std::string& payload, std::size_t next_stop, const std::vector<Row>& r) {
    checkpoint_header(payload, params, opts, next_stop, r);
  };
  if (opts.on_checkpoint) plan.written = [&](const std::vector<Row>& r) { opts.on_checkpoint(params, r); };
  const detail::CheckpointPlan* checkpoints = opts.checkpoints && !ckpt.empty() ? &plan : nullptr;
  if (!sim.switched()) {
    // Checkpointed as the cooling is, so that a run stopped during a long equilibration resumes there.
    detail::Checkpointer equilibration(checkpoints);
    sim.equilibrate([&] { equilibration.offer(0, rows, [&sim](std::string& out) { sim.save_state(out); }); });
  }
  if (opts.check) check_or_throw(sim);
  const auto on_sync = [&opts](const Simulation& s) {
    if (opts.check) check_or_throw(s);
  };
  static_cast<RunResult&>(res) =
      run_protocol(sim, opts, run_provenance(params, opts).lines(), first_stop, std::move(rows), on_sync, progress,
                   checkpoints);
  res.tc_elastic = sim.tc_elastic_collisions();
  if (res.stopped_by == RunResult::StoppedBy::collapse) {
    const std::string message = res.stop_message;
    throw RunCollapsed(message, {std::move(res)});
  }
  if (opts.check) check_or_throw(sim);
  return res;
}

std::vector<SimRunResult> run_replicas(const Params& params, const RunOptions& opts, int replicas, int threads,
                                       const Progress& progress) {
  validate_replicas(replicas, threads);
  validate(params);
  validate(opts);
  check_run_cost(params.N, estimate_or_haff(opts.cost, params.material.eps), opts.tau_max, replicas, params.equilibration);
  detail::check_memory("N", params.N, sim_bytes_per_sphere, detail::concurrent_replicas(replicas, threads));
  const auto replica_params = [&params](int k) {
    Params p = params;
    p.stream = params.stream + static_cast<std::uint64_t>(k);
    return p;
  };
  // A resume goes ahead only if every replica can resume: one missing or unreadable checkpoint must not leave the
  // others run on (their checkpoints rewritten) while the run as a whole is refused.
  if (opts.resume && replicas > 1 && !opts.dir.empty())
    for (int k = 0; k < replicas; ++k) {
      const std::filesystem::path dir = std::filesystem::path(opts.dir) / fmt::format("replica_{:03d}", k);
      std::vector<Row> rows;
      const Simulation s = decode_checkpoint((dir / "checkpoint.bin").string(), replica_params(k), opts, rows);
      if (s.switched() && s.tau() > opts.tau_max)
        throw InvalidParameter("tau-max", fmt::format("> {} (the checkpoint's tau)", s.tau()), opts.tau_max);
    }
  detail::ReplicaProgress replica_progress(replicas, progress);
  std::vector<SimRunResult> results = run_on_replicas<SimRunResult>(replicas, threads, [&](int k) {
    const Params p = replica_params(k);
    RunOptions o = opts;
    if (replicas > 1 && !opts.dir.empty()) o.dir = detail::make_replica_dir(opts.dir, k);
    try {
      return run(p, o, replica_progress.of(k));
    } catch (const RunCollapsed& e) {
      return e.results().front();  // the others run on
    }
  });
  // Collapse is reported after every replica has ended (other errors were rethrown above), in replica order.
  int collapsed = 0, first = -1;
  for (int k = 0; k < replicas; ++k)
    if (results[static_cast<std::size_t>(k)].stopped_by == RunResult::StoppedBy::collapse) {
      ++collapsed;
      if (first < 0) first = k;
    }
  if (collapsed == 0) return results;
  const std::string msg = replicas == 1 ? results[0].stop_message
                                        : fmt::format("{} of {} replicas collapsed; replica {}: {}", collapsed, replicas,
                                                      first, results[static_cast<std::size_t>(first)].stop_message);
  throw RunCollapsed(msg, std::move(results));
}

}  // namespace roughcool::sim
