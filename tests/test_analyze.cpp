// Snapshot analysis on synthetic snapshots with known answers: a Maxwellian gas, an imposed shear flow, planted fast
// spinners, a log-normal spin sample, lattice positions; mismatched snapshots; and a real run's snapshots.
#include "roughcool/compare/analyze.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "fixtures.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/random.hpp"

using namespace roughcool;
using namespace roughcool::compare;
using sim::Snapshot;

namespace {

constexpr double pi = std::numbers::pi;

// N spheres, Maxwellian velocities (unit variance per component) and spins (variance w_var), uniform positions
// in a box of side L (no positions when L = 0).
Snapshot maxwellian(std::size_t N, double L, std::uint64_t seed, double w_var = 1.0) {
  RandomStream rng(seed, 0);
  Snapshot s;
  s.N = N;
  s.tau = 1;
  s.seed = seed;
  s.provenance = "model: synthetic\neps: 0.9\n";
  for (std::size_t i = 0; i < 3 * N; ++i) {
    s.v.push_back(rng.normal());
    s.w.push_back(std::sqrt(w_var) * rng.normal());
    if (L > 0) s.r.push_back(L * rng.uniform());
  }
  if (L > 0) s.box_length = L;
  return s;
}

double get(const nlohmann::ordered_json& j, const char* section, const char* name) {
  return j.at(section).at(name).get<double>();
}

}  // namespace

TEST_CASE("analyze: a Maxwellian gas at uniform positions is Gaussian and homogeneous") {
  const Snapshot s = maxwellian(20000, 40.0, 1);
  const auto j = analysis_json(analyze_snapshots({s}, {"maxwell"}, {}));
  // Gaussian moments: kurtosis 3, Sonine coefficients 0, no alignment. Standard errors at n = 20000: per-component
  // kurtosis sqrt(24/n)/sqrt(3) = 0.02, a20 ~ sqrt(8/(15 n)) = 0.005, P2 sqrt(1/(5 n)) = 0.003.
  CHECK(get(j, "velocity", "v_kurtosis") == Approx(3.0).margin(0.08));
  CHECK(get(j, "velocity", "w_kurtosis") == Approx(3.0).margin(0.08));
  CHECK(get(j, "velocity", "a20") == Approx(0.0).margin(0.025));
  CHECK(get(j, "velocity", "a02") == Approx(0.0).margin(0.025));
  CHECK(get(j, "velocity", "a11") == Approx(0.0).margin(0.025));
  CHECK(get(j, "velocity", "p2_alignment") == Approx(0.0).margin(0.013));
  // |omega| is Maxwell distributed, not log-normal: the Maxwellian of the same median fits, the log-normal does not.
  CHECK(j["spin"]["maxwellian_verdict"] == "consistent");
  CHECK(j["spin"]["lognormal_verdict"] == "rejected");
  CHECK(get(j, "spin", "fast_spinner_count") == 0.0);
  CHECK(get(j, "spin", "fast_spinner_share") == 0.0);
  // The median of the Maxwell law of unit variance per component is 1.5381722 (chi with 3 degrees of freedom).
  CHECK(get(j, "spin", "median_abs_omega") == Approx(1.5381722).epsilon(0.01));
  // Flow fraction 0 within its noise; the rest at their ideal-gas values within a few standard deviations.
  const double f = get(j, "spatial", "flow_energy_fraction"), noise = get(j, "spatial", "flow_energy_fraction_noise");
  CHECK(noise > 0);
  CHECK(std::abs(f) < 4 * noise);
  CHECK(get(j, "spatial", "local_temperature_ratio") == Approx(1.0).margin(4 * noise));
  CHECK(get(j, "spatial", "cell_density_variance") == Approx(1.0).margin(4 * std::sqrt(2.0 / 63)));
  // |rho(k)|^2/N and the mode energies are exponential variables of mean 1: the mean of 3 (6 transverse) has sd 0.58
  // (0.41).
  CHECK(get(j, "spatial", "S_kmin") == Approx(1.0).margin(2.0));
  CHECK(get(j, "spatial", "longitudinal_mode_energy") == Approx(1.0).margin(2.0));
  CHECK(get(j, "spatial", "transverse_mode_energy") == Approx(1.0).margin(1.5));
  CHECK(j["spatial"]["homogeneous"] == true);
}

TEST_CASE("analyze: an imposed shear u = A sin(2 pi y / L) gives the flow fraction and mode energy it implies") {
  const std::size_t N = 20000;
  const double L = 40.0, A = 1.0;
  Snapshot s = maxwellian(N, L, 2);
  for (std::size_t i = 0; i < N; ++i) s.v[3 * i] += A * std::sin(2 * pi * s.r[3 * i + 1] / L);
  const auto j = analysis_json(analyze_snapshots({s}, {"shear"}, {}));
  // Cell average of the flow over a slab of width L/4: A sin(2 pi y_c/L) sinc(pi/4), mean square over the four
  // slab centres A^2 sinc^2/2; energy per particle of the thermal motion 3 (unit variance) plus A^2/2 of the flow.
  const double sinc = std::sin(pi / 4) / (pi / 4);
  const double expected = A * A * sinc * sinc / 2 / (3.0 + A * A / 2);
  CHECK(get(j, "spatial", "flow_energy_fraction") == Approx(expected).margin(0.005));
  // Transverse modes: at k = 2 pi/L e_y the x component carries |sum A sin e^{-i k y}|^2 = (A N/2)^2; the flow adds
  // A^2/2 per particle to the x component at k along z; T = 1 + A^2/6.
  const double T = 1.0 + A * A / 6;
  const double transverse = (6.0 + A * A * N / 4 + A * A / 2) / (6 * T);
  CHECK(get(j, "spatial", "transverse_mode_energy") == Approx(transverse).epsilon(0.05));
  CHECK(j["spatial"]["homogeneous"] == false);
  CHECK(j["spatial"]["inhomogeneous_by"][0] == "flow_energy_fraction");
  // The local temperature excludes the resolved flow: (3 + A^2/2 (1 - sinc^2)) / (3 + A^2/2).
  CHECK(get(j, "spatial", "local_temperature_ratio") ==
        Approx((3.0 + A * A / 2 * (1 - sinc * sinc)) / (3.0 + A * A / 2)).margin(0.005));
}

TEST_CASE("analyze: planted fast spinners are counted exactly and followed between snapshots") {
  const std::size_t N = 4000;  // 1e-3 N = 4 top spinners
  const double W = 1000.0;     // 650 times the median |omega| of the bulk
  const auto planted = [&](std::uint64_t seed, std::size_t first, double tau) {
    Snapshot s = maxwellian(N, 0.0, seed);
    s.seed = 9;  // one run: the same seed, stream and provenance
    s.tau = tau;
    for (std::size_t k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) s.w[3 * (first + k) + d] = d == static_cast<int>(k % 3) ? W : 0.0;
    return s;
  };
  const Snapshot a = planted(11, 0, 1), b = planted(12, 0, 2), c = planted(13, 10, 3);
  double bulk = 0;
  for (std::size_t i = 4; i < N; ++i)
    for (int d = 0; d < 3; ++d) bulk += a.w[3 * i + d] * a.w[3 * i + d];
  const Analysis an = analyze_snapshots({c, a, b}, {"c", "a", "b"}, {});  // out of order: sorted by tau
  REQUIRE(an.snapshots[1].spin.has_value());
  CHECK(an.snapshots[1].spin->fast_spinner_count == 4);
  CHECK(an.snapshots[1].spin->fast_spinner_share == Approx(4 * W * W / (4 * W * W + bulk)).epsilon(1e-12));
  CHECK(an.snapshots[1].top_spinners.size() == 4);
  // a -> b keeps all four, b -> c none.
  CHECK(an.persistence.pairs == 2);
  CHECK(an.persistence.top == 4);
  CHECK(an.persistence.mean == 0.5);
  CHECK(an.persistence.se == 0.5);
  CHECK(an.persistence.chance == 4.0 / N);
  const auto j = analysis_json(an);
  CHECK(j["spin"]["fast_spinner_count"] == 4.0);
  CHECK(j["spin"].contains("fast_spinner_count_se"));
  CHECK(j["spatial"].is_string());  // no positions: not applicable
}

TEST_CASE("analyze: the same snapshot twice is refused, and one snapshot's census is a whole number") {
  // Regressions: `analyze S.h5 S.h5` printed means with standard errors of 0; one snapshot's count printed as 4.0.
  const Snapshot a = maxwellian(400, 10.0, 5);
  CHECK_THROWS_WITH(analyze_snapshots({a, a}, {"s.h5", "copy.h5"}, {}),
                    "snapshots 's.h5' and 'copy.h5' hold the same state: give each snapshot once");
  Snapshot b = maxwellian(400, 10.0, 5);
  b.w[0] = 1e3;
  const auto j = analysis_json(analyze_snapshots({b}, {"b"}, {}));
  REQUIRE(j["spin"]["fast_spinner_count"].is_number_integer());
  CHECK(j["spin"]["fast_spinner_count"] == 1);
}

TEST_CASE("analyze: a log-normal spin sample passes the log-normal test and fails the Maxwellian one") {
  const std::size_t N = 5000;
  RandomStream rng(5, 0);
  Snapshot s = maxwellian(N, 0.0, 5);
  double mean_log = 0;
  for (std::size_t i = 0; i < N; ++i) {
    // Isotropic direction times exp(0.3 + 2 Z).
    double u[3], n2 = 0;
    for (double& x : u) {
      x = rng.normal();
      n2 += x * x;
    }
    const double g = rng.normal(), m = std::exp(0.3 + 2.0 * g);
    mean_log += (0.3 + 2.0 * g) / N;
    for (int d = 0; d < 3; ++d) s.w[3 * i + d] = m * u[d] / std::sqrt(n2);
  }
  const Analysis an = analyze_snapshots({s}, {"lognormal"}, {});
  const SpinDistribution& d = *an.snapshots[0].spin;
  CHECK(d.lognormal_mu == Approx(mean_log).epsilon(1e-9));
  CHECK(d.lognormal_sigma == Approx(2.0).epsilon(0.05));
  CHECK(d.lognormal_ks < d.lognormal_ks_critical);
  CHECK(d.maxwellian_ks > d.maxwellian_ks_critical);
  // Stephens' 5 % points: 0.895 / (sqrt(n) - 0.01 + 0.85/sqrt(n)) and 1.358 / (sqrt(n) + 0.12 + 0.11/sqrt(n)).
  CHECK(d.lognormal_ks_critical == Approx(0.895 / (std::sqrt(5000.0) - 0.01 + 0.85 / std::sqrt(5000.0))));
  CHECK(d.maxwellian_ks_critical == Approx(1.358 / (std::sqrt(5000.0) + 0.12 + 0.11 / std::sqrt(5000.0))));
}

TEST_CASE("analyze: lattice positions have S(k) = 0 at the smallest wave vector and N at a reciprocal vector") {
  const int m = 16;  // 16^3 sites, spacing 1.5
  const double L = 1.5 * m;
  Snapshot s = maxwellian(static_cast<std::size_t>(m * m * m), L, 6);
  std::size_t i = 0;
  for (int z = 0; z < m; ++z)
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x, ++i) {
        s.r[3 * i] = (x + 0.5) * L / m;
        s.r[3 * i + 1] = (y + 0.5) * L / m;
        s.r[3 * i + 2] = (z + 0.5) * L / m;
      }
  const double N = m * m * m;
  // sum over a full period of exp(-2 pi i x/L) vanishes; at k = 2 pi m/L every phase is the same (x = pi for the
  // half-spacing offset) and |sum|^2 = N^2.
  CHECK(structure_factor(s.r, L, {1, 0, 0}) < 1e-20);
  CHECK(structure_factor(s.r, L, {m, 0, 0}) == Approx(N).epsilon(1e-9));
  CHECK(structure_factor(s.r, L, {m, m, 0}) == Approx(N).epsilon(1e-9));
  const SpatialStatistics sp = *analyze_snapshot(s, {}).spatial;
  CHECK(sp.S_kmin < 1e-20);
  CHECK(sp.cell_density_variance == 0.0);  // 4^3 sites in every cell of the 4^3 grid
  CHECK(sp.homogeneous);
}

TEST_CASE("analyze: mismatched snapshots and a bad grid are refused") {
  const Snapshot a = maxwellian(100, 10.0, 1);
  Snapshot b = maxwellian(200, 10.0, 1);
  CHECK_THROWS_AS(analyze_snapshots({a, b}, {"a", "b"}, {}), InputError);
  Snapshot c = maxwellian(100, 0.0, 2);
  CHECK_THROWS_AS(analyze_snapshots({a, c}, {"a", "c"}, {}), InputError);
  Snapshot d = maxwellian(100, 10.0, 3);
  d.provenance = "model: synthetic\neps: 0.5\n";
  try {
    analyze_snapshots({a, d}, {"a", "d"}, {});
    FAIL("snapshots of different eps were averaged");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "snapshot 'd' does not match 'a': eps = 0.5 against 0.9");
  }
  AnalyzeOptions o;
  o.grid = 1;
  CHECK_THROWS_AS(analyze_snapshot(a, o), InvalidParameter);
  o.grid = max_analyze_grid + 1;
  CHECK_THROWS_AS(analyze_snapshot(a, o), InvalidParameter);
}

TEST_CASE("analyze: the snapshots of a short event-driven run are homogeneous and Gaussian-like") {
  sim::Params p;
  p.N = 1000;
  p.seed = 2;
  sim::RunOptions o;
  o.tau_max = 4.0;
  o.snapshot_tau = {2.0, 4.0};
  o.dir = test::fresh_dir("analyze_run").string();
  const auto res = sim::run(p, o);
  std::vector<Snapshot> snaps;
  for (const auto& f : res.snapshots) snaps.push_back(sim::read_snapshot(f));
  const auto j = analysis_json(analyze_snapshots(snaps, res.snapshots, {}));
  CHECK(j["spatial"]["homogeneous"] == true);
  CHECK(j["spatial"].contains("flow_energy_fraction_se"));
  CHECK(j["persistence"]["pairs"] == 1);
  // Early in the cooling the translational velocities stay close to Gaussian (|a20| of order 0.01 in theory).
  CHECK(get(j, "velocity", "v_kurtosis") == Approx(3.0).margin(0.3));
}

TEST_CASE("analyze: the packing fraction of a snapshot without positions is the recorded one, or said to be absent") {
  // With positions: the snapshot's own.
  Snapshot a = maxwellian(100, 10.0, 1);
  a.phi = 0.0523;
  CHECK(packing_fraction_of(a).phi == 0.0523);
  // An event-driven snapshot of the binary format (no positions) whose provenance records phi: that value, not
  // "not applicable".
  Snapshot b = maxwellian(100, 0.0, 1);
  b.provenance = "program: roughcool\ncommand: sim\nmodel: walton\nN: 100\nphi: 0.101\ntc: 0\n";
  const auto pb = packing_fraction_of(b);
  REQUIRE(pb.phi.has_value());
  CHECK(*pb.phi == 0.101);
  CHECK_THAT(pb.note, Catch::Matchers::Contains("provenance"));
  CHECK_THAT(pb.note, !Catch::Matchers::Contains("not applicable"));
  // DSMC: not applicable. Nothing recorded: said so.
  Snapshot c = b;
  c.provenance = "program: roughcool\ncommand: dsmc\nphi_reading: does not enter\n";
  CHECK_FALSE(packing_fraction_of(c).phi.has_value());
  CHECK_THAT(packing_fraction_of(c).note, Catch::Matchers::StartsWith("not applicable: DSMC"));
  Snapshot d = b;
  d.provenance = "program: roughcool\ncommand: sim\nphi: many\n";
  CHECK_FALSE(packing_fraction_of(d).phi.has_value());
  CHECK_THAT(packing_fraction_of(d).note, Catch::Matchers::StartsWith("not recorded"));
}
