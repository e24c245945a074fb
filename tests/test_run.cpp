// The protocol driver: restart identity, replica determinism, checkpoint corruption, time grid, bad input, and
// runs stopped by inelastic collapse (the rows before it are kept, alone and among replicas).
#include "roughcool/sim/run.hpp"
#include "fixtures.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "roughcool/sim/snapshot.hpp"

using namespace roughcool;
using namespace roughcool::sim;
namespace fs = std::filesystem;

namespace {
Params small() {
  Params p;
  p.N = 600;
  p.material = {0.8, 0.4, 0.3, -1.0, 0.4};
  p.equilibration = 30;
  p.epoch = 5;
  p.seed = 42;
  return p;
}
fs::path fresh_dir(const std::string& name) { return test::fresh_dir("run_" + name); }
bool same_rows(const std::vector<Row>& a, const std::vector<Row>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Row)) == 0;
}
}  // namespace

TEST_CASE("run: a run resumed from its checkpoint is bit-identical to an uninterrupted one") {
  const Params p = small();
  RunOptions o;
  o.tau_max = 200;
  o.checkpoint_seconds = 0;  // checkpoint at every synchronisation point
  o.dir = fresh_dir("straight").string();
  const SimRunResult straight = run(p, o);

  RunOptions a = o;
  a.dir = fresh_dir("resumed").string();
  a.tau_max = 40;
  const SimRunResult first = run(p, a);
  REQUIRE(fs::exists(fs::path(a.dir) / "checkpoint.bin"));
  RunOptions b = a;
  b.tau_max = 200;
  b.resume = true;
  const SimRunResult second = run(p, b);
  CHECK(second.resumed);
  CHECK(second.resumed_from_tau > 10);
  CHECK(second.resumed_from_tau < 40);
  CHECK(same_rows(straight.rows, second.rows));
  CHECK(straight.collisions == second.collisions);
}

TEST_CASE("run: a run stopped during the equilibration resumes there, bit-identical to an uninterrupted one") {
  const Params p = small();  // 30 collisions per particle of equilibration, a synchronisation point every 5
  RunOptions o;
  o.tau_max = 50;
  o.checkpoint_seconds = 0;
  o.dir = fresh_dir("equilibration_straight").string();
  const SimRunResult straight = run(p, o);

  RunOptions a = o;
  a.dir = fresh_dir("equilibration_stopped").string();
  struct Stopped {};
  int written = 0;
  a.on_checkpoint = [&](const Params&, const std::vector<Row>& rows) {
    CHECK(rows.empty());  // no row before the switch
    if (++written == 2) throw Stopped{};
  };
  CHECK_THROWS_AS(run(p, a), Stopped);
  REQUIRE(written == 2);
  REQUIRE(fs::exists(fs::path(a.dir) / "checkpoint.bin"));
  RunOptions b = o;
  b.dir = a.dir;
  b.resume = true;
  const SimRunResult resumed = run(p, b);
  CHECK(resumed.resumed);
  CHECK(resumed.resumed_from_tau == 0.0);
  CHECK(same_rows(straight.rows, resumed.rows));
  CHECK(straight.collisions == resumed.collisions);
}

TEST_CASE("run: on_checkpoint gets the rows so far, each time a prefix of the final series") {
  const Params p = small();
  RunOptions o;
  o.tau_max = 100;
  o.checkpoint_seconds = 0;
  o.dir = fresh_dir("on_checkpoint").string();
  std::vector<std::vector<Row>> seen;
  o.on_checkpoint = [&](const Params& q, const std::vector<Row>& rows) {
    CHECK(q.stream == p.stream);
    seen.push_back(rows);
  };
  const SimRunResult r = run(p, o);
  REQUIRE(seen.size() >= 2);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    REQUIRE(seen[k].size() < r.rows.size());
    CHECK(std::memcmp(seen[k].data(), r.rows.data(), seen[k].size() * sizeof(Row)) == 0);
    if (k > 0) CHECK(seen[k].size() >= seen[k - 1].size());
  }
  CHECK(seen.back().size() > seen.front().size());
}

TEST_CASE("run: replicas are independent of the thread count and have distinct streams") {
  Params p = small();
  p.N = 400;
  RunOptions o;
  o.tau_max = 20;
  const auto one = run_replicas(p, o, 3, 1);
  const auto two = run_replicas(p, o, 3, 2);
  REQUIRE(one.size() == 3);
  for (int k = 0; k < 3; ++k) CHECK(same_rows(one[k].rows, two[k].rows));
  CHECK_FALSE(same_rows(one[0].rows, one[1].rows));
  const auto m = replica_means(one);
  REQUIRE(m.size() == one[0].rows.size());
  const auto& last = m.back();
  const double mean = (one[0].rows.back().T + one[1].rows.back().T + one[2].rows.back().T) / 3;
  CHECK(last[1] == Approx(mean).epsilon(1e-14));
  CHECK(last[2] > 0);
}

TEST_CASE("run: a corrupt, foreign or missing checkpoint is an InputError") {
  const Params p = small();
  RunOptions o;
  o.tau_max = 30;
  o.checkpoint_seconds = 0;
  o.dir = fresh_dir("corrupt").string();
  run(p, o);
  const fs::path ck = fs::path(o.dir) / "checkpoint.bin";
  std::string bytes;
  {
    std::ifstream in(ck, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  RunOptions r = o;
  r.resume = true;
  r.tau_max = 60;
  SECTION("flipped byte: checksum") {
    bytes[bytes.size() / 2] ^= 0x5a;
    std::ofstream(ck, std::ios::binary) << bytes;
    CHECK_THROWS_AS(run(p, r), InputError);
  }
  SECTION("truncated") {
    std::ofstream(ck, std::ios::binary) << bytes.substr(0, bytes.size() - 100);
    CHECK_THROWS_AS(run(p, r), InputError);
  }
  SECTION("different parameters") {
    Params q = p;
    q.material.eps = 0.7;
    CHECK_THROWS_AS(run(q, r), InputError);
  }
  SECTION("missing") {
    fs::remove(ck);
    CHECK_THROWS_AS(run(p, r), InputError);
  }
}

TEST_CASE("run: snapshots hold the state at the requested tau") {
  const Params p = small();
  RunOptions o;
  o.tau_max = 10;
  o.snapshot_tau = {0.5, 10};
  o.dir = fresh_dir("snap").string();
  const SimRunResult r = run(p, o);
  REQUIRE(r.snapshots.size() == 2);
  const Snapshot s = read_snapshot(r.snapshots[1]);
  CHECK(s.N == p.N);
  CHECK(s.tau == 10);
  // Independent recomputation of T_tr and T_rot from the stored arrays (about the means, I = q/4).
  double m[3] = {0, 0, 0}, mw[3] = {0, 0, 0};
  for (std::size_t i = 0; i < s.N; ++i)
    for (int d = 0; d < 3; ++d) {
      m[d] += s.v_phys(i, d) / s.N;
      mw[d] += s.w_phys(i, d) / s.N;
    }
  double t = 0, tr = 0;
  for (std::size_t i = 0; i < s.N; ++i)
    for (int d = 0; d < 3; ++d) {
      t += std::pow(s.v_phys(i, d) - m[d], 2);
      tr += std::pow(s.w_phys(i, d) - mw[d], 2);
    }
  CHECK(t / (3.0 * s.N) == Approx(r.rows.back().T).epsilon(1e-12));
  CHECK(0.1 * tr / (3.0 * s.N) == Approx(r.rows.back().R).epsilon(1e-12));
}

TEST_CASE("run: time grid and bad options") {
  RunOptions o;
  o.tau_max = 100;
  o.points_per_decade = 2;
  o.tau_first = 1;
  const auto g = tau_grid(o);
  REQUIRE(g.size() == 6);  // 0, 1, 3.16, 10, 31.6, 100
  CHECK(g[0] == 0);
  CHECK(g[3] == Approx(10));
  CHECK(g.back() == 100);
  o.tau_max = 0;
  CHECK_THROWS_AS(validate(o), InvalidParameter);
  o.tau_max = 10;
  o.snapshot_tau = {5, 3};
  CHECK_THROWS_AS(validate(o), InvalidParameter);
  o.snapshot_tau = {20};
  CHECK_THROWS_AS(validate(o), InvalidParameter);
  o.snapshot_tau = {};
  CHECK_THROWS_AS(run_replicas(small(), o, 0), InvalidParameter);
}

namespace {
// Smooth (mu = 0) spheres at eps = 0.1, N = 500, seed 1: inelastic collapse at tau = 1.92, after 24 grid points
// (measured; McNamara & Young 1994: collapse needs eps below a threshold, here well above 0.1 at N = 500).
Params collapsing() {
  Params p;
  p.N = 500;
  p.material = {0.1, 0.0, 0.5, -1.0, 0.4};
  p.seed = 1;
  return p;
}
// The rows a stopped run must hold: grid points strictly before the stop, in order, finite, and physically
// sensible for smooth inelastic spheres (energy only decreases, spins stay zero, collision count grows).
void check_rows_before(const SimRunResult& r, const RunOptions& o) {
  const std::vector<double> grid = tau_grid(o);
  std::size_t expected = 0;
  while (expected < grid.size() && grid[expected] < r.stopped_at_tau) ++expected;
  REQUIRE(r.rows.size() == expected);
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const Row& x = r.rows[i];
    INFO("row " << i << " tau = " << x.tau);
    CHECK(x.tau == grid[i]);
    CHECK(std::isfinite(x.T));
    CHECK(x.T > 0);
    CHECK(x.R == 0);
    if (i > 0) {
      CHECK(x.tau > r.rows[i - 1].tau);
      CHECK(x.T <= r.rows[i - 1].T);
      CHECK(x.collisions_per_particle >= r.rows[i - 1].collisions_per_particle);
    }
  }
}
}  // namespace

TEST_CASE("run: inelastic collapse stops the run with every row measured before it") {
  const Params p = collapsing();
  RunOptions o;
  o.tau_max = 100;
  o.checkpoint_seconds = 0;
  o.dir = fresh_dir("collapse").string();
  std::vector<SimRunResult> got;
  try {
    run(p, o);
    FAIL("expected inelastic collapse");
  } catch (const RunCollapsed& e) {
    got = e.results();
    CHECK(std::string(e.what()).find("inelastic collapse") != std::string::npos);
  }
  REQUIRE(got.size() == 1);
  const SimRunResult& r = got[0];
  CHECK(r.stopped_by == SimRunResult::StoppedBy::collapse);
  CHECK(r.stop_message.find("inelastic collapse") != std::string::npos);
  CHECK(r.stopped_at_tau > 0.1);  // not at the switch: there are rows to keep
  CHECK(r.stopped_at_tau < o.tau_max);
  check_rows_before(r, o);
  CHECK(r.rows.size() > 10);
  CHECK(r.rows[0].T == Approx(1.0).epsilon(1e-12));
  // A RunCollapsed is a CollapseDetected (a SolverFailure): callers that want complete runs are unaffected.
  CHECK_THROWS_AS(run(p, o), CollapseDetected);

  // The checkpoint guarantee holds for a collapsing run too: resumed, it reaches the same collapse with the same
  // rows (the trajectory from a synchronisation point is deterministic).
  REQUIRE(fs::exists(fs::path(o.dir) / "checkpoint.bin"));
  RunOptions again = o;
  again.resume = true;
  try {
    run(p, again);
    FAIL("expected inelastic collapse after resuming");
  } catch (const RunCollapsed& e) {
    REQUIRE(e.results().size() == 1);
    const SimRunResult& s = e.results()[0];
    CHECK(s.resumed);
    CHECK(s.stopped_at_tau == r.stopped_at_tau);
    CHECK(same_rows(s.rows, r.rows));
  }
}

TEST_CASE("run: a collapsing replica keeps its rows, the others run to tau_max, means over the common rows") {
  // Streams 0, 1, 2 of collapsing() collapse at tau = 1.92, 23.3, 9.15 (measured): with tau_max = 5 only
  // replica 0 stops early.
  const Params p = collapsing();
  RunOptions o;
  o.tau_max = 5;
  const auto collect = [&](int threads) {
    try {
      run_replicas(p, o, 3, threads);
    } catch (const RunCollapsed& e) {
      CHECK(std::string(e.what()).find("1 of 3 replicas collapsed; replica 0: inelastic collapse") == 0);
      return e.results();
    }
    FAIL("expected inelastic collapse");
    return std::vector<SimRunResult>{};
  };
  const std::vector<SimRunResult> got = collect(2);
  REQUIRE(got.size() == 3);
  CHECK(got[0].stopped_by == SimRunResult::StoppedBy::collapse);
  check_rows_before(got[0], o);
  for (int k = 1; k < 3; ++k) {
    CHECK(got[k].stopped_by == SimRunResult::StoppedBy::tau_max);
    CHECK(got[k].rows.size() == tau_grid(o).size());
  }
  // Same results whatever the thread count, collapse or not.
  const std::vector<SimRunResult> one = collect(1);
  REQUIRE(one.size() == 3);
  for (int k = 0; k < 3; ++k) CHECK(same_rows(one[k].rows, got[k].rows));
  // The means are over all three replicas, at the grid points all of them reached.
  const auto m = replica_means(got);
  REQUIRE(m.size() == got[0].rows.size());
  const std::size_t i = m.size() - 1;
  CHECK(m[i][0] == got[0].rows[i].tau);
  CHECK(m[i][1] == Approx((got[0].rows[i].T + got[1].rows[i].T + got[2].rows[i].T) / 3).epsilon(1e-14));
}

TEST_CASE("run: work_fraction follows the collisions a run makes, elastic and cooling") {
  // Reference: the collision counts of the run itself (rows: collisions per particle at each tau), against the
  // fraction estimated from tau and the measured T_tr alone. Smooth spheres cool by Haff's law, so the estimate
  // should hold to the statistical scatter of T_tr at N = 1000 (~3 %); log(1 + tau)/log(1 + tau_max), the
  // estimate it replaces, is 3x off at tau = 10 (0.52 against 0.17 for eps = 0.9).
  for (const double eps : {1.0, 0.9}) {
    Params p;
    p.N = 1000;
    p.material = {eps, 0.0, 0.5, -1.0, 0.4};
    p.equilibration = 20;
    p.seed = 5;
    RunOptions o;
    o.tau_max = 100;
    o.points_per_decade = 5;
    const SimRunResult r = run(p, o);
    const double total = r.rows.back().collisions_per_particle;
    for (const Row& row : r.rows) {
      if (row.tau < 10) continue;
      INFO("eps " << eps << " tau " << row.tau);
      CHECK(work_fraction(row.tau, row.T, o.tau_max) == Approx(row.collisions_per_particle / total).epsilon(0.05));
    }
  }
  CHECK(work_fraction(0.0, 1.0, 10.0) == 0.0);
  CHECK(work_fraction(10.0, 0.01, 10.0) == Approx(1.0));
}
