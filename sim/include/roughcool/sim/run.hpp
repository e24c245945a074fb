#pragma once
// The paper's protocol with the event-driven engine: lattice start, equilibration, switch, free cooling to
// tau_max on the time grid of protocol.hpp, snapshots, periodic checkpoints and resumption, and independent
// replicas on threads.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "roughcool/sim/protocol.hpp"
#include "roughcool/sim/simulation.hpp"

namespace roughcool::sim {

struct RunOptions : SeriesOptions {
  double checkpoint_seconds = 60.0;   ///< wall time between checkpoints (taken at synchronisation points); 0 = all
  bool checkpoints = true;
  bool resume = false;                ///< continue from dir/checkpoint.bin
  bool check = false;                 ///< check_invariants() at every synchronisation point and at the end
  /// Called after each checkpoint is written, with the run's parameters (stream id) and the rows so far: lets
  /// the caller keep a partial time series on disk. Called from the replica's thread.
  std::function<void(const Params&, const std::vector<Row>&)> on_checkpoint;
};

/// Longest run: beyond it the run time grows by ~8x per decade of tau even at N = 100 (measured: 0.1 s at 1e20,
/// 4 s at 1e22), for no new physics.
inline constexpr double sim_max_tau = 1e18;

/// Throws InvalidParameter for bad options.
void validate(const RunOptions& o);

/// What makes an event-driven run: model, method and every parameter of `p` and `o` (one list for the series
/// metadata and each snapshot; a caller adds what it alone knows, such as the number of replicas).
Provenance run_provenance(const Params& p, const RunOptions& o);

/// What one event-driven replica measured.
struct SimRunResult : RunResult {
  std::uint64_t tc_elastic = 0;           ///< collisions made elastic by the t_c model
  bool resumed = false;
  double resumed_from_tau = 0;
};

/// Thrown by run() and run_replicas() when inelastic collapse stopped a replica. It is a CollapseDetected, so
/// callers that only want complete runs see the old behaviour; callers that keep what was measured (the CLI)
/// find it in results(): the one replica for run(), all replicas in order for run_replicas() (those that reached
/// tau_max and those with stopped_by == collapse). what() is the first collapsed replica's message.
class RunCollapsed : public CollapseDetected {
 public:
  RunCollapsed(const std::string& message, std::vector<SimRunResult> results)
      : CollapseDetected(message), results_(std::move(results)) {}
  const std::vector<SimRunResult>& results() const noexcept { return results_; }

 private:
  std::vector<SimRunResult> results_;
};

/// One replica (params.stream is its stream id). Throws InputError for an unreadable or corrupt checkpoint and
/// RunCollapsed (with the rows measured before) on inelastic collapse. The checkpoint stays as last written.
SimRunResult run(const Params& params, const RunOptions& opts, const Progress& progress = {});

/// M replicas with stream ids 0..M-1 on `threads` threads (0 = all cores). Replica k writes into
/// dir/replica_k when M > 1. Results come back in replica order, so output is independent of threads. If any
/// replica collapses, all replicas still run to their end, then RunCollapsed carries all results.
std::vector<SimRunResult> run_replicas(const Params& params, const RunOptions& opts, int replicas, int threads = 0,
                                       const Progress& progress = {});

}  // namespace roughcool::sim
