#include "series_output.hpp"

#include <cmath>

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

void write_series(const Provenance& meta, const Table& t, const std::string& file, bool json) {
  for (const auto& row : t.rows)
    for (double x : row)
      if (!std::isfinite(x)) throw SolverFailure("non-finite value in the time series");
  write_table(meta, t, false, file);
  if (json) print_table_summary(meta, t, file);
}

}  // namespace roughcool::app
