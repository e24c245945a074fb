#pragma once
// Time series of the simulation commands (sim, dsmc): one replica's rows, or means and standard errors.
#include <string>
#include <vector>

#include "output.hpp"
#include "roughcool/sim/run.hpp"

namespace roughcool::app {

/// tau,T,R,collisions_per_particle for one replica; with more, the replica means and their standard errors
/// (and a "statistics" entry in meta).
Table series_table(const std::vector<sim::RunResult>& results, Provenance& meta);
/// One replica's rows.
Table replica_rows(const sim::RunResult& result);
/// Refuses non-finite values (SolverFailure), writes the CSV atomically, and with json prints the summary.
void write_series(const Provenance& meta, const Table& t, const std::string& file, bool json);

}  // namespace roughcool::app
