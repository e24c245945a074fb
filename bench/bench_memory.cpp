// Memory latency and memory-level parallelism of the machine, for reading the simulator's benchmark
// (docs/bench/sim.md): an event of the engine is a chain of dependent loads into its state, so the time a
// dependent load takes at the state's size bounds the throughput at that size.
// Usage: bench_memory [MB ...]   (default 0.5 4 30 200)
// For each size: one random cyclic permutation of 64-byte lines (on 2 MiB huge pages where the kernel grants them,
// as the engine's arrays), walked (a) as one chain of dependent loads and (b) as 16 independent chains at once.
#include <fmt/format.h>
#ifdef __linux__
#include <sys/mman.h>
#endif
#include <time.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

namespace {

double seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

volatile std::uint64_t sink;

struct alignas(64) Line {
  std::uint64_t next;
  std::uint64_t pad[7];
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> sizes_mb;
  for (int a = 1; a < argc; ++a) {
    const double mb = std::atof(argv[a]);
    if (!(mb > 0 && mb <= 1e5)) {
      fmt::print(stderr, "bench_memory: size = '{}' is out of range: allowed (0, 1e5] MB\n", argv[a]);
      return 2;
    }
    sizes_mb.push_back(mb);
  }
  if (sizes_mb.empty()) sizes_mb = {0.5, 4, 30, 200};
  constexpr std::size_t huge = std::size_t{2} << 20;
  constexpr int chains = 16;
  fmt::print("# random cyclic walk over 64-byte lines; ns per load (CPU time)\n");
  fmt::print("{:>10} {:>16} {:>22} {:>8}\n", "MB", "dependent chain", "16 independent chains", "ratio");
  for (const double mb : sizes_mb) {
    const std::size_t n = std::max<std::size_t>(64, static_cast<std::size_t>(mb * 1e6) / sizeof(Line));
    const std::size_t bytes = (n * sizeof(Line) + huge - 1) / huge * huge;
    auto* line = static_cast<Line*>(std::aligned_alloc(huge, bytes));
    if (!line) {
      fmt::print(stderr, "bench_memory: cannot allocate {} MB\n", mb);
      return 2;
    }
#ifdef __linux__
    madvise(line, bytes, MADV_HUGEPAGE);
#endif
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937_64 rng(12345);
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t k = 0; k < n; ++k) line[order[k]].next = order[(k + 1) % n];
    const std::size_t loads = 20'000'000;

    std::uint64_t p = order[0];
    double t0 = seconds();
    for (std::size_t k = 0; k < loads; ++k) p = line[p].next;
    const double chain_ns = (seconds() - t0) / static_cast<double>(loads) * 1e9;

    std::uint64_t q[chains];
    for (int c = 0; c < chains; ++c) q[c] = order[static_cast<std::size_t>(c) * n / chains];
    t0 = seconds();
    for (std::size_t k = 0; k < loads / chains; ++k)
      for (auto& x : q) x = line[x].next;
    const double parallel_ns = (seconds() - t0) / static_cast<double>(loads) * 1e9;

    for (const auto x : q) p ^= x;
    sink = p;  // a volatile store keeps the walks from being optimised away
    fmt::print("{:>10.1f} {:>16.1f} {:>22.1f} {:>8.1f}\n", mb, chain_ns, parallel_ns, chain_ns / parallel_ns);
    std::free(line);
  }
}
