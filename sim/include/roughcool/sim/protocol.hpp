#pragma once
// The run protocol shared by both engines (the event-driven simulation, simulation.hpp, and DSMC, dsmc.hpp):
// the time-series grid and the snapshot times, the loop that drives an engine through them, replicas on threads
// and their means, snapshot files with provenance, progress, and the framing of checkpoint files.
//
// The loop is generic over an engine (the RunEngine concept): it needs `advance_to(tau)`, `observe()`,
// `snapshot()` and `collisions()`; an engine that also has `save_state()` (CheckpointableEngine) can be
// checkpointed at its synchronisation points. Observers are plain callables called at every synchronisation
// point. No virtual call: the loop is instantiated for each engine.
#include <chrono>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "roughcool/sim/snapshot.hpp"
#include "roughcool/sim/snapshot_hdf5.hpp"
#include "roughcool/theory/enum_names.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::sim {

/// One time-series row: tau, T = T_tr / T_tr(0), R = T_rot / T_tr(0), collisions per particle.
struct Row {
  double tau, T, R, collisions_per_particle;
};

/// Measured state in physical units (temperatures in units of T_tr(0)).
struct Observables {
  double tau = 0;                       ///< nu sqrt(T_tr(0)) t since the start of the cooling run
  double T_tr = 0;                      ///< translational temperature about the mean velocity
  double T_rot = 0;                     ///< rotational temperature (I/m per axis) about the mean angular velocity
  double collisions_per_particle = 0;   ///< since the start of the cooling run
};

/// The work of a run by some model of its cooling: collisions per particle from tau = 0 to a given tau (increasing),
/// and the model's name for messages. The engines depend on the collision rule only, so the caller supplies it
/// (the toolkit's commands integrate Eq. (18): hcs_collisions_per_particle in theory/cooling.hpp); without one,
/// Haff's law with the material's eps (haff_collision_estimate).
struct CollisionEstimate {
  std::function<double(double tau)> per_particle;
  std::string model;
};

/// Where a run stops and what it writes: the time-series grid, snapshot times and the output directory.
struct SeriesOptions {
  double tau_max = 100.0;             ///< > 0
  int points_per_decade = 10;         ///< time-series grid: tau = 0, 10^(k/ppd) >= tau_first, ..., tau_max
  double tau_first = 0.01;            ///< first nonzero grid point, in (0, tau_max]
  std::vector<double> snapshot_tau;   ///< strictly increasing, in (0, tau_max]
  std::string dir;                    ///< directory for snapshots (and checkpoints); "" = write nothing
  CollisionEstimate cost;             ///< the run budget's model of the work; empty = Haff's law with eps
};

/// Throws InvalidParameter for bad options (tau_first must not exceed tau_max).
void validate(const SeriesOptions& o);

/// Most replicas of one run: more would take as long as that many runs; larger statistics want larger N.
inline constexpr int max_replicas = 10000;
/// Most time-series points per decade of tau.
inline constexpr int max_points_per_decade = 1000;
/// Most threads for the replicas (0 = all cores).
inline constexpr int max_threads = 1024;

/// How a run uses its output directory (docs/sim.md, "Output directories").
enum class DirectoryUse {
  fresh,    ///< refuse a directory holding another run's files
  replace,  ///< remove another run's files first
  resume,   ///< continue the run whose checkpoint is there
};

/// Guards a run's output directory. Construction checks it for `use` (InputError for `fresh` when it holds another
/// run's files: checkpoint.bin, timeseries.csv, series.csv, snapshot_*.h5 (snapshot_*.bin of older runs) or replica_* directories; with
/// `replace` they are removed first). The caller then creates it. If the run fails (the guard is destroyed
/// without keep()), a directory that did not exist before and is still empty is removed again.
/// The InputError of a RunDirectory for a fresh run into a directory that holds another run's files.
class DirectoryInUse : public InputError {
 public:
  DirectoryInUse(const std::string& what, bool resumable) : InputError(what), resumable_(resumable) {}
  /// The other run left a checkpoint: it can be resumed.
  bool resumable() const noexcept { return resumable_; }

 private:
  bool resumable_;
};

class RunDirectory {
 public:
  RunDirectory(std::string dir, DirectoryUse use);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  /// The run succeeded (or left files worth keeping): the directory stays.
  void keep() noexcept { keep_ = true; }

 private:
  std::string dir_;
  bool existed_ = false, keep_ = false;
};

/// What every engine's provenance records after its own parameters: the time grid, the random stream, how tau is
/// defined for that engine (`tau_definition`) and how T and R are measured.
Provenance& record_series(Provenance& p, const SeriesOptions& o, std::uint64_t seed, std::uint64_t stream,
                          std::string_view tau_definition);

/// The time-series grid for tau_max (the grid points below tau_max do not depend on tau_max, so series of
/// different lengths agree where they overlap).
std::vector<double> tau_grid(const SeriesOptions& o);

/// Name of the snapshot file for the k-th requested tau (an HDF5 file, snapshot_hdf5.hpp).
std::string snapshot_name(std::size_t k, double tau);

/// Progress callback: fraction of the run's collisions done, in [0, 1] (work_fraction()).
using Progress = std::function<void(double)>;

/// Fraction of the collisions from tau = 0 to tau_max made by tau, from Haff's law fitted to the measured
/// T_tr(tau): sqrt(T_tr) = 1/(1 + gamma tau) and collisions per unit tau ~ sqrt(T_tr) give
/// ln(1 + gamma tau) / ln(1 + gamma tau_max), and tau / tau_max for gamma = 0 (elastic). Exact for smooth
/// spheres in the homogeneous cooling state; a progress estimate otherwise.
double work_fraction(double tau, double T_tr, double tau_max);

/// Thrown by an engine that cannot go on (the event-driven engine's inelastic collapse): the rows measured
/// before stay valid, and the protocol returns them with stopped_by == StoppedBy::collapse. A SolverFailure.
class EngineStopped : public SolverFailure {
 public:
  using SolverFailure::SolverFailure;
};

/// What one replica measured.
struct RunResult {
  std::vector<Row> rows;
  std::uint64_t collisions = 0;           ///< since the start of the cooling run
  std::vector<std::string> snapshots;     ///< files written
  /// How the run ended. `collapse`: the engine stopped early (EngineStopped); `rows` and `snapshots` then hold
  /// every grid point and snapshot before it.
  enum class StoppedBy { tau_max, collapse };
  StoppedBy stopped_by = StoppedBy::tau_max;
  double stopped_at_tau = 0;              ///< tau at which the engine stopped early
  std::string stop_message;               ///< the EngineStopped message; empty for StoppedBy::tau_max
};

/// What the protocol needs of an engine. `advance_to(tau)` processes events up to tau and returns true, or
/// stops earlier at a synchronisation point and returns false (the protocol then calls its observers and calls
/// again). `snapshot()` fills every field but tau and provenance.
template <class E>
concept RunEngine = requires(E& e, const E& c, double tau) {
  { e.advance_to(tau) } -> std::same_as<bool>;
  { c.observe() } -> std::same_as<Observables>;
  { c.snapshot() } -> std::same_as<Snapshot>;
  { c.collisions() } -> std::convertible_to<std::uint64_t>;
};

/// An engine whose state at a synchronisation point can be saved (appended to a string) and restored.
template <class E>
concept CheckpointableEngine = RunEngine<E> && requires(const E& c, std::string& out) {
  c.save_state(out);
  { c.at_sync_point() } -> std::same_as<bool>;
};

/// Mean and standard error over all replicas at each grid point: tau, T, T_se, R, R_se, cpp, cpp_se. Only the
/// grid points every replica reached (all of them unless one stopped early), so each mean is over the same M.
std::vector<std::vector<double>> replica_means(const std::vector<const std::vector<Row>*>& rows);
template <class Result>
  requires std::derived_from<Result, RunResult>
std::vector<std::vector<double>> replica_means(const std::vector<Result>& results) {
  std::vector<const std::vector<Row>*> rows;
  for (const auto& r : results) rows.push_back(&r.rows);
  return replica_means(rows);
}

/// Most collisions one command may ask for, all replicas together: about four months at 1e6 collisions per second.
inline constexpr double max_run_collisions = 1e13;
/// Collisions per particle from tau = 0 to tau_max on Haff's law with restitution eps, (3/4) ln(1 + g tau) / g with
/// g = (1 - eps^2)/8 ((3/4) tau for eps = 1): each particle collides (3/4) sqrt(T) times per unit tau. Friction
/// dissipates more (far more where eps is close to 1); a large initial spin feeds T for a while.
double haff_collisions_per_particle(double eps, double tau_max);
/// haff_collisions_per_particle as a CollisionEstimate.
CollisionEstimate haff_collision_estimate(double eps);
/// `estimate`, or Haff's law with eps when it is empty.
CollisionEstimate estimate_or_haff(const CollisionEstimate& estimate, double eps);
/// Collisions of a whole run: N particles in each of `replicas` runs to tau_max by `estimate`, plus
/// `setup_per_particle` collisions per particle before tau = 0 (the event-driven equilibration); a collision counts
/// for both its particles, so that is N (setup + estimate) / 2 per replica.
double estimated_run_collisions(std::size_t N, const CollisionEstimate& estimate, double tau_max, int replicas,
                                double setup_per_particle = 0.0);
/// InvalidParameter naming tau-max, with the longest run that stays within max_run_collisions, when N particles in
/// each of `replicas` runs would make more collisions than that by `estimate`, after `setup_per_particle`
/// collisions per particle before tau = 0 (the event-driven equilibration); naming equilibration when that alone
/// takes more than half the budget.
void check_run_cost(std::size_t N, const CollisionEstimate& estimate, double tau_max, int replicas,
                    double setup_per_particle = 0.0);
/// InvalidParameter unless replicas in [1, max_replicas] and threads >= 0.
void validate_replicas(int replicas, int threads);

namespace detail {

/// The times the protocol stops at: the time-series grid and the snapshot times, merged.
struct StopPoint {
  double tau;
  bool row;   ///< a time-series row is written here
  int snap;   ///< index of the snapshot taken here, -1 = none
};
std::vector<StopPoint> stop_points(const SeriesOptions& opts);

/// The first stop at or after tau: where a run resumed from a checkpoint taken at tau continues. InputError
/// naming `path` unless the rows that precede it are exactly `rows`, at the same times: the time grid may change
/// (another tau_first, say) where the run has not been yet, not where it has rows.
std::size_t resume_stop(const std::vector<StopPoint>& stops, double tau, const std::vector<Row>& rows,
                        const std::string& path);

/// Runs job(k) for k = 0..replicas-1 on min(replicas, threads) threads (threads = 0: all cores); after all have
/// finished, the first exception in replica order is rethrown.
void for_each_replica(int replicas, int threads, const std::function<void(int)>& job);
/// dir/replica_kkk, created; InputError if it cannot be.
std::string make_replica_dir(const std::string& dir, int k);
/// Memory a run can have now, in bytes: MemAvailable of /proc/meminfo (else the physical memory), within the
/// cgroup's limit if one is set; 0 if unknown.
double available_memory_bytes();
/// InvalidParameter naming `name` (a count, at `count`) unless `concurrent` runs of `count` objects of about
/// `bytes_each` bytes fit in the machine's memory: refused up front rather than ending in an allocation failure.
void check_memory(const char* name, std::size_t count, double bytes_each, int concurrent);
/// How many replicas run at once on `threads` threads (0 = all cores).
int concurrent_replicas(int replicas, int threads);

/// The progress of M replicas as one: the mean of their fractions done, passed to `progress` from whichever
/// replica's thread reports.
class ReplicaProgress {
 public:
  ReplicaProgress(int replicas, const Progress& progress)
      : done_(static_cast<std::size_t>(replicas), 0.0), progress_(progress) {}
  /// Replica k's callback; empty when there is nobody to report to.
  Progress of(int k) {
    if (!progress_) return {};
    return [this, k](double f) {
      std::lock_guard<std::mutex> lock(m_);
      done_[static_cast<std::size_t>(k)] = f;
      double s = 0;
      for (double x : done_) s += x;
      progress_(s / static_cast<double>(done_.size()));
    };
  }

 private:
  std::vector<double> done_;
  const Progress& progress_;
  std::mutex m_;
};

/// Checkpoint files: 8-byte magic, uint32 version, uint32 0, uint64 payload size, payload, CRC-32 of the payload.
/// Written atomically without a framed copy of the payload.
void write_checkpoint(const std::string& path, std::string_view magic, std::uint32_t version,
                      const std::string& payload);
/// The payload of a checkpoint file; InputError naming the file if it is missing, foreign or corrupt.
std::string read_checkpoint(const std::string& path, std::string_view magic, std::uint32_t version);

/// When to write checkpoints: every `seconds` of wall time at a synchronisation point, and at the end of the
/// run the last synchronisation point's state if it is newer than the file (so that a run that ends before the
/// next one is due still leaves its latest checkpoint, and can be extended).
struct CheckpointPlan {
  std::string path;
  std::string_view magic;  ///< 8 bytes
  std::uint32_t version = 0;
  double seconds = 60.0;
  /// Appends what precedes the engine state: the run's identity and the protocol's state (next stop, rows).
  std::function<void(std::string& payload, std::size_t next_stop, const std::vector<Row>& rows)> header;
  /// Called after each checkpoint written at a synchronisation point, with the rows so far.
  std::function<void(const std::vector<Row>&)> written;
};

class Checkpointer {
 public:
  explicit Checkpointer(const CheckpointPlan* plan) : plan_(plan), last_(std::chrono::steady_clock::now()) {}
  /// At a synchronisation point on the way to stop `next_stop`; `save` appends the engine state.
  template <class Save>
  void offer(std::size_t next_stop, const std::vector<Row>& rows, Save&& save) {
    if (!plan_) return;
    payload_.clear();  // one buffer reused at every synchronisation point: its capacity is allocated once
    plan_->header(payload_, next_stop, rows);
    save(payload_);
    pending_ = true;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= plan_->seconds) {
      write();
      last_ = std::chrono::steady_clock::now();
      if (plan_->written) plan_->written(rows);
    }
  }
  /// The state at the start of the run, kept to be written at its end if no later one is: a run shorter than
  /// its first synchronisation point still leaves a checkpoint.
  template <class Save>
  void hold(std::size_t next_stop, const std::vector<Row>& rows, Save&& save) {
    if (!plan_) return;
    payload_.clear();
    plan_->header(payload_, next_stop, rows);
    save(payload_);
    pending_ = true;
  }
  /// At the end of a complete run.
  void finish() {
    if (plan_ && pending_) write();
  }

 private:
  void write();
  const CheckpointPlan* plan_;
  std::chrono::steady_clock::time_point last_;
  std::string payload_;
  bool pending_ = false;
};

}  // namespace detail

/// Drives `engine` through the stop points of `o` from stop `first_stop` on, appending to `rows` (the rows of
/// the stops before it). At every stop and every synchronisation point: progress; at every synchronisation point
/// also on_sync(engine) and a checkpoint when `ckpt` is given (checkpointable engines only). Snapshots go to o.dir
/// with `provenance`. An EngineStopped ends the run early with what was measured (the checkpoint then stays as
/// last written).
template <RunEngine E, class OnSync>
RunResult run_protocol(E& engine, const SeriesOptions& o, const std::string& provenance, std::size_t first_stop,
                       std::vector<Row> rows, OnSync&& on_sync, const Progress& progress = {},
                       const detail::CheckpointPlan* ckpt = nullptr) {
  const std::vector<detail::StopPoint> stops = detail::stop_points(o);
  RunResult res;
  res.rows = std::move(rows);
  res.rows.reserve(stops.size());
  detail::Checkpointer checkpointer(ckpt);
  if constexpr (CheckpointableEngine<E>)
    if (engine.at_sync_point())
      checkpointer.hold(first_stop, res.rows, [&engine](std::string& out) { engine.save_state(out); });
  try {
    for (std::size_t k = first_stop; k < stops.size(); ++k) {
      const detail::StopPoint& sp = stops[k];
      while (!engine.advance_to(sp.tau)) {
        on_sync(engine);
        if (progress) {
          const Observables ob = engine.observe();
          progress(work_fraction(ob.tau, ob.T_tr, o.tau_max));
        }
        if constexpr (CheckpointableEngine<E>)
          checkpointer.offer(k, res.rows, [&engine](std::string& out) { engine.save_state(out); });
      }
      const Observables ob = engine.observe();
      if (sp.row) res.rows.push_back({sp.tau, ob.T_tr, ob.T_rot, ob.collisions_per_particle});
      if (progress) progress(work_fraction(ob.tau, ob.T_tr, o.tau_max));
      if (sp.snap >= 0 && !o.dir.empty()) {
        Snapshot s = engine.snapshot();
        s.tau = sp.tau;
        s.provenance = provenance;
        const std::string f =
            (std::filesystem::path(o.dir) / snapshot_name(static_cast<std::size_t>(sp.snap), sp.tau)).string();
        write_snapshot_hdf5(f, s);
        res.snapshots.push_back(f);
      }
    }
  } catch (const EngineStopped& e) {
    res.collisions = engine.collisions();
    res.stopped_by = RunResult::StoppedBy::collapse;
    res.stopped_at_tau = engine.observe().tau;
    res.stop_message = e.what();
    return res;
  }
  checkpointer.finish();
  if (progress) progress(1.0);
  res.collisions = engine.collisions();
  return res;
}

/// Runs job(k) -> Result for replicas k = 0..M-1 (M <= max_replicas) on `threads` threads (0 = all cores); results in replica order,
/// so they do not depend on the thread count. The first exception in replica order is rethrown after all ended.
template <class Result, class Job>
std::vector<Result> run_on_replicas(int replicas, int threads, Job&& job) {
  validate_replicas(replicas, threads);
  std::vector<Result> results(static_cast<std::size_t>(replicas));
  detail::for_each_replica(replicas, threads, [&](int k) { results[static_cast<std::size_t>(k)] = job(k); });
  return results;
}

}  // namespace roughcool::sim

template <>
struct roughcool::EnumNames<roughcool::sim::DirectoryUse> {
  static constexpr std::string_view parameter = "directory use";
  static constexpr std::array table{EnumName{sim::DirectoryUse::fresh, "fresh"},
                                    EnumName{sim::DirectoryUse::replace, "replace"},
                                    EnumName{sim::DirectoryUse::resume, "resume"}};
};
template <>
struct roughcool::EnumNames<roughcool::sim::RunResult::StoppedBy> {
  static constexpr std::string_view parameter = "stopped_by";
  static constexpr std::array table{EnumName{sim::RunResult::StoppedBy::tau_max, "tau_max"},
                                    EnumName{sim::RunResult::StoppedBy::collapse, "inelastic collapse"}};
};
