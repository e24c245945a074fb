#pragma once
// The times a driver stops at: the time-series grid and the snapshot times, merged (private to sim/).
#include <vector>

#include "roughcool/sim/run.hpp"

namespace roughcool::sim::detail {

struct StopPoint {
  double tau;
  bool row;   ///< a time-series row is written here
  int snap;   ///< index of the snapshot taken here, -1 = none
};

inline std::vector<StopPoint> stop_points(const RunOptions& opts) {
  const std::vector<double> grid = tau_grid(opts);
  std::vector<StopPoint> stops;
  for (std::size_t a = 0, b = 0; a < grid.size() || b < opts.snapshot_tau.size();) {
    if (b == opts.snapshot_tau.size() || (a < grid.size() && grid[a] < opts.snapshot_tau[b])) {
      stops.push_back({grid[a++], true, -1});
    } else if (a < grid.size() && grid[a] == opts.snapshot_tau[b]) {
      stops.push_back({grid[a++], true, static_cast<int>(b++)});
    } else {
      stops.push_back({opts.snapshot_tau[b], false, static_cast<int>(b)});
      ++b;
    }
  }
  return stops;
}

}  // namespace roughcool::sim::detail
