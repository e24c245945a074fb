// The run protocol of protocol.hpp with a toy engine whose temperatures are known in closed form: stop points,
// rows, snapshots, early stops, replica means against hand-computed values, checkpoint framing and the rules
// for output directories.
#include "roughcool/sim/protocol.hpp"
#include "fixtures.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace roughcool;
using namespace roughcool::sim;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) { return test::fresh_dir("protocol_" + name); }

// T = 1/(1 + tau)^2 (Haff's law with gamma = 1), R = T/2, one collision per unit tau; stops at a
// "synchronisation point" every `sync` in tau, and stops early at `stop_at`.
struct ToyEngine {
  double tau = 0, sync = 0.7, stop_at = 1e300;
  double next_sync = 0.7;
  int syncs = 0;
  bool advance_to(double t) {
    if (t > stop_at) throw EngineStopped("toy stopped");
    if (t > next_sync) {
      tau = next_sync;
      next_sync += sync;
      return false;
    }
    tau = t;
    return true;
  }
  Observables observe() const {
    const double T = 1.0 / ((1 + tau) * (1 + tau));
    return {tau, T, 0.5 * T, tau};
  }
  Snapshot snapshot() const {
    Snapshot s;
    s.N = 1;
    s.T_tr = observe().T_tr;
    s.v = {1, 2, 3};
    s.w = {4, 5, 6};
    return s;
  }
  std::uint64_t collisions() const { return static_cast<std::uint64_t>(tau); }
};
static_assert(RunEngine<ToyEngine>);
static_assert(!CheckpointableEngine<ToyEngine>);
}  // namespace

TEST_CASE("protocol: rows at every grid point, observers at every synchronisation point, snapshots in the dir") {
  SeriesOptions o;
  o.tau_max = 3;
  o.points_per_decade = 2;
  o.tau_first = 0.1;
  o.snapshot_tau = {0.5, 3};
  o.dir = fresh_dir("rows").string();
  ToyEngine e;
  int synced = 0;
  std::vector<double> progress;
  const RunResult r =
      run_protocol(e, o, "program: toy\n", 0, {}, [&](const ToyEngine&) { ++synced; },
                   [&](double f) { progress.push_back(f); });
  // Grid: 0, 10^(k/2) >= 0.1 below 3 (0.1, 0.316, 1, 3.16 > 3 excluded), then 3.
  const std::vector<double> grid = {0, 0.1, std::pow(10.0, -0.5), 1, 3};
  REQUIRE(r.rows.size() == grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    CHECK(r.rows[k].tau == Approx(grid[k]).epsilon(1e-14));
    CHECK(r.rows[k].T == Approx(1 / ((1 + grid[k]) * (1 + grid[k]))).epsilon(1e-14));
    CHECK(r.rows[k].R == Approx(0.5 / ((1 + grid[k]) * (1 + grid[k]))).epsilon(1e-14));
  }
  CHECK(synced == 4);  // 0.7, 1.4, 2.1, 2.8 on the way to 3
  CHECK(progress.back() == 1.0);
  REQUIRE(r.snapshots.size() == 2);
  const Snapshot s = read_snapshot(r.snapshots[0]);
  CHECK(s.tau == 0.5);
  CHECK(s.provenance == "program: toy\n");
  CHECK(s.w[2] == 6);
  CHECK(r.stopped_by == RunResult::StoppedBy::tau_max);
}

TEST_CASE("protocol: an engine that stops early keeps the rows before") {
  SeriesOptions o;
  o.tau_max = 10;
  o.points_per_decade = 1;
  o.tau_first = 1;
  ToyEngine e;
  e.stop_at = 5;
  const RunResult r = run_protocol(e, o, "", 0, {}, [](const ToyEngine&) {});
  CHECK(r.stopped_by == RunResult::StoppedBy::collapse);
  CHECK(r.stop_message == "toy stopped");
  REQUIRE(r.rows.size() == 2);  // tau = 0 and 1; 10 is past the stop
  CHECK(r.rows[1].tau == 1);
}

TEST_CASE("protocol: tau_first after tau_max is refused") {
  SeriesOptions o;
  o.tau_max = 1;
  o.tau_first = 100;
  CHECK_THROWS_AS(validate(o), InvalidParameter);
  o.tau_first = 1;
  CHECK_NOTHROW(validate(o));
}

TEST_CASE("protocol: replica means and standard errors, over the rows every replica reached") {
  // Three replicas with T = 1, 2, 6 at the shared rows: mean 3, sample variance ((-2)^2 + 1 + 9)/2 = 7,
  // standard error sqrt(7/3). The third replica has one more row, which is left out.
  std::vector<RunResult> r(3);
  const double T[3] = {1, 2, 6};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 2 + (k == 2); ++i) r[k].rows.push_back({double(i), T[k], 2 * T[k], 10.0 * i});
  const auto m = replica_means(r);
  REQUIRE(m.size() == 2);
  CHECK(m[1][0] == 1);
  CHECK(m[1][1] == Approx(3.0));
  CHECK(m[1][2] == Approx(std::sqrt(7.0 / 3.0)));
  CHECK(m[1][3] == Approx(6.0));
  CHECK(m[1][4] == Approx(2 * std::sqrt(7.0 / 3.0)));
  CHECK(m[1][5] == Approx(10.0));
  CHECK(m[1][6] == 0.0);
  CHECK_THROWS_AS(validate_replicas(max_replicas + 1, 0), InvalidParameter);
}

TEST_CASE("protocol: checkpoint framing round trip, corruption and directories refused") {
  const fs::path d = fresh_dir("ckpt");
  const std::string f = (d / "checkpoint.bin").string();
  const std::string payload = "the engine's state";
  detail::write_checkpoint(f, "TESTCKPT", 7, payload);
  CHECK(detail::read_checkpoint(f, "TESTCKPT", 7) == payload);
  CHECK_THROWS_AS(detail::read_checkpoint(f, "TESTCKPT", 8), InputError);
  CHECK_THROWS_AS(detail::read_checkpoint(f, "OTHERMAG", 7), InputError);
  {
    std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(30);
    io.put('X');
  }
  CHECK_THROWS_AS(detail::read_checkpoint(f, "TESTCKPT", 7), InputError);
  fs::create_directories(d / "dir.bin");
  CHECK_THROWS_AS(detail::read_checkpoint((d / "dir.bin").string(), "TESTCKPT", 7), InputError);
}

TEST_CASE("protocol: a directory holding another run's files is refused, replaced on request, and a failed run "
          "leaves no empty directory") {
  const fs::path d = fresh_dir("dirs");
  std::ofstream(d / "timeseries.csv") << "x";
  std::ofstream(d / "snapshot_000_tau_1.bin") << "x";
  std::ofstream(d / "notes.txt") << "mine";
  fs::create_directories(d / "replica_001");
  CHECK_THROWS_AS(RunDirectory(d.string(), DirectoryUse::fresh), InputError);
  CHECK_NOTHROW(RunDirectory(d.string(), DirectoryUse::resume));
  { RunDirectory keep(d.string(), DirectoryUse::replace); }
  CHECK(!fs::exists(d / "timeseries.csv"));
  CHECK(!fs::exists(d / "snapshot_000_tau_1.bin"));
  CHECK(!fs::exists(d / "replica_001"));
  CHECK(fs::exists(d / "notes.txt"));  // not a run's file
  const fs::path created = d / "new";
  {
    RunDirectory guard(created.string(), DirectoryUse::fresh);
    fs::create_directories(created);
  }  // failed: destroyed without keep()
  CHECK(!fs::exists(created));
  {
    RunDirectory guard(created.string(), DirectoryUse::fresh);
    fs::create_directories(created);
    guard.keep();
  }
  CHECK(fs::exists(created));
}

TEST_CASE("protocol: the run budget refuses a run beyond max_run_collisions with the longest run within it") {
  const auto range = [](double x) {
    char b[64];
    std::snprintf(b, sizeof b, "(0, %.3g]", x);
    return std::string(b);
  };
  // Haff's law: (3/4) ln(1 + g tau)/g per particle, inverted by hand for the longest tau_max.
  const double eps = 0.9, g = (1 - eps * eps) / 8;
  const std::size_t N = 1'000'000'000;
  const int replicas = 10;
  // A collision counts for both its particles: 2e13 / (N replicas) collisions per particle.
  const double per_particle = 2 * max_run_collisions / (static_cast<double>(N) * replicas);
  const double longest = std::expm1(g * per_particle / 0.75) / g;
  CHECK_NOTHROW(check_run_cost(N, haff_collision_estimate(eps), 0.99 * longest, replicas));
  try {
    check_run_cost(N, haff_collision_estimate(eps), 1.01 * longest, replicas);
    FAIL("not refused");
  } catch (const InvalidParameter& e) {
    CHECK(e.name() == "tau-max");
    CHECK_THAT(e.allowed(), Catch::Contains(range(longest)));
    CHECK_THAT(e.allowed(), Catch::Contains("by Haff's law at eps = 0.9"));
  }
  // A caller's estimate is the one used: one collision per particle per unit tau.
  const CollisionEstimate linear{[](double tau) { return tau; }, "one per unit tau"};
  CHECK_NOTHROW(check_run_cost(N, linear, 0.99 * per_particle, replicas));
  CHECK_THROWS_WITH(check_run_cost(N, linear, 1.01 * per_particle, replicas),
                    Catch::Contains(range(per_particle)) && Catch::Contains("by one per unit tau"));
  CHECK(estimate_or_haff({}, eps).per_particle(10.0) == haff_collisions_per_particle(eps, 10.0));
  CHECK(estimate_or_haff(linear, eps).per_particle(10.0) == 10.0);
}
