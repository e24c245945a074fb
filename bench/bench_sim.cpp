// Collisions per CPU-second of the event-driven engine at phi = 0.101 (docs/bench/sim.md).
// Usage: bench_sim [N ...] [--repeats R] [--collisions-per-particle C] [--warmup W] [--epoch E] [--calendar-only]
// For every N: elastic smooth spheres and Walton cooling (eps 0.9, mu 0.5, beta0 0.5), each with the calendar
// queue and with the binary-heap variant, measured side by side in the same process; medians over R repeats.
#include <fmt/format.h>
#include <time.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "roughcool/sim/simulation.hpp"

using namespace roughcool;

static double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int main(int argc, char** argv) {
  std::vector<std::size_t> Ns;
  int repeats = 3;
  double cpp = 4.0;
  double epoch = 20.0;
  double warmup = 10.0;  // collisions per particle from the lattice start before measuring  // collisions per particle measured (after 10 per particle of warm-up)
  std::vector<sim::QueueKind> queues{sim::QueueKind::calendar, sim::QueueKind::binary_heap};
  for (int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    if (s == "--repeats") repeats = std::atoi(argv[++a]);
    else if (s == "--collisions-per-particle") cpp = std::atof(argv[++a]);
    else if (s == "--calendar-only") queues = {sim::QueueKind::calendar};
    else if (s == "--epoch") epoch = std::atof(argv[++a]);
    else if (s == "--warmup") warmup = std::atof(argv[++a]);
    else Ns.push_back(static_cast<std::size_t>(std::atof(s.c_str())));
  }
  if (Ns.empty()) Ns = {3250, 32000};
  fmt::print("# phi = 0.101; medians of {} repeats; {} collisions per particle measured after {} of warm-up\n",
             repeats, cpp, warmup);
  fmt::print("{:>8} {:>8} {:>9} {:>14} {:>10} {:>12}\n", "N", "model", "queue", "coll/CPU-s", "min..max", "bytes/part");
  for (std::size_t N : Ns) {
    for (int model = 0; model < 2; ++model) {
      for (auto q : queues) {
        std::vector<double> rates;
        std::size_t bytes = 0;
        for (int r = 0; r < repeats; ++r) {
          sim::Params p;
          p.N = N;
          p.phi = 0.101;
          p.queue = q;
          p.seed = 12345 + static_cast<std::uint64_t>(r);
          if (model == 0) {
            p.material = {1.0, 0.0, 1.0, -1.0, 0.4};  // elastic smooth
          } else {
            p.material = {0.9, 0.5, 0.5, -1.0, 0.4};  // Walton cooling
          }
          p.epoch = epoch;
          p.equilibration = warmup;  // warm-up (elastic smooth), leaves the lattice
          sim::Simulation s(p);
          s.equilibrate();
          const auto n = static_cast<std::uint64_t>(cpp * static_cast<double>(N) / 2);
          const auto st0 = s.stats();
          const double t0 = cpu_seconds();
          s.run_collisions(n);
          const double t1 = cpu_seconds();
          const auto st1 = s.stats();
          if (r == 0 && std::getenv("BENCH_STATS"))
            fmt::print("# per collision: stale {:.3f} crossings {:.3f} cells {:.2f} pair tests {:.2f}\n",
                       double(st1.stale_events - st0.stale_events) / n, double(st1.crossings - st0.crossings) / n,
                       double(st1.cells_scanned - st0.cells_scanned) / n, double(st1.pair_tests - st0.pair_tests) / n);
          rates.push_back(static_cast<double>(n) / (t1 - t0));
          bytes = s.memory_bytes();
        }
        std::sort(rates.begin(), rates.end());
        fmt::print("{:>8} {:>8} {:>9} {:>14.4g} {:>4.3g}..{:<4.3g} {:>12.1f}\n", N, model == 0 ? "smooth" : "walton",
                   q == sim::QueueKind::calendar ? "calendar" : "heap", rates[rates.size() / 2], rates.front(),
                   rates.back(), static_cast<double>(bytes) / static_cast<double>(N));
        std::fflush(stdout);
      }
    }
  }
}
