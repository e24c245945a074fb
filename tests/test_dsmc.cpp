// Tests of the homogeneous DSMC (sim/dsmc.hpp). Reference values come from independent routes: Haff's law
// (exact for smooth spheres under the Gaussian closure) with the first Sonine correction of van Noije & Ernst,
// conservation laws, equipartition, the closed-form rates of Eq. (18) (where the Gaussian closure is exact, at a
// Maxwellian start) and the integrated theory. Statistical tolerances are multiples of measured standard errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "roughcool/sim/dsmc.hpp"
#include "fixtures.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/hcs_rates.hpp"

using namespace roughcool;
using namespace roughcool::sim;

namespace {
Material material(double eps, double mu, double beta0) { return test::make(eps, mu, beta0); }
SeriesOptions grid(double tau_max, int ppd = 5, double tau_first = 1.0) {
  SeriesOptions o;
  o.tau_max = tau_max;
  o.points_per_decade = ppd;
  o.tau_first = tau_first;
  return o;
}
// First Sonine coefficient of the HCS of smooth inelastic spheres in d = 3, van Noije & Ernst, Granular Matter 1,
// 57 (1998), Eq. (29): a2 = 16 (1-e)(1-2e^2) / (9 + 24 d - e (41 - 8 d) + 30 (1-e) e^2).
double sonine_a2(double e) {
  const double d = 3;
  return 16 * (1 - e) * (1 - 2 * e * e) / (9 + 24 * d - e * (41 - 8 * d) + 30 * (1 - e) * e * e);
}
}  // namespace

TEST_CASE("rate constant: elastic smooth spheres collide 3/4 times per particle per unit tau") {
  DsmcParams p;
  p.N = 20000;
  p.material = material(1.0, 0.0, 0.5);
  p.seed = 11;
  // Both pairings; grouped with groups of ~256 (78 groups of random sizes) re-drawn every half collision per
  // particle: the rate must not depend on the groups' sizes.
  for (const DsmcPairing pairing : {DsmcPairing::uniform, DsmcPairing::grouped}) {
    p.pairing = pairing;
    p.group = 256;
    p.regroup = 0.5;
    Dsmc d(p);
    d.run_to_tau(20.0);
    const double cpp = 2.0 * static_cast<double>(d.collisions()) / static_cast<double>(p.N);
    INFO("pairing " << enum_name(pairing));
    // Enskog: (3/4) sqrt(T) per unit tau, T = 1 exactly (elastic). 1.5e5 collisions: relative sd ~ 1/sqrt(1.5e5)
    // = 0.26%; 1% is ~4 sd. The zero-momentum constraint changes the rate by O(1/N) = 5e-5 only.
    CHECK(cpp == Approx(15.0).epsilon(0.01));
    CHECK(d.T_tr() == Approx(1.0).epsilon(1e-12));
    if (pairing == DsmcPairing::uniform) continue;
    // Re-draws every 0.5 collisions per particle at (3/4) per unit tau: every 2/3 tau, 30 by tau = 20.
    CHECK(d.regroupings() >= 30);
    CHECK(d.regroupings() <= 31);
    // run_collisions ends at the first common time after n collisions: at most a few groups' candidates beyond.
    const auto c0 = d.collisions();
    d.run_collisions(1000);
    CHECK(d.collisions() >= c0 + 1000);
    CHECK(d.collisions() < c0 + 1100);
  }
}

TEST_CASE("smooth inelastic spheres follow Haff's law with the Sonine correction") {
  const double eps = 0.9;
  DsmcParams p;
  p.N = 20000;
  p.material = material(eps, 0.0, 0.5);
  p.seed = 5;
  const auto res = run_dsmc_replicas(p, grid(1000.0, 2, 10.0), 4, 1);
  const auto m = replica_means(res);
  const double a2 = sonine_a2(eps);  // -0.0146: the HCS is slightly non-Gaussian
  for (const auto& row : m) {
    const double tau = row[0], T = row[1], se = row[2];
    if (tau < 100) continue;
    const double haff = std::pow(1 + (1 - eps * eps) * tau / 8, -2);
    // Cooling rate zeta = zeta0 (1 + 3 a2 / 16) (van Noije & Ernst Eq. (30)); at late times T ~ zeta^-2 tau^-2,
    // so T/T_Haff -> (1 + 3 a2/16)^-2 = 1.0055. Tolerance: 4 standard errors plus 0.2% for the O(a2^2) terms and
    // the transient of ~ 5 collisions per particle in which a2 builds up from 0 (at most 3 a2/16 * 2 * 5/100).
    const double corrected = std::pow(1 + (1 + 3 * a2 / 16) * (1 - eps * eps) * tau / 8, -2);
    INFO("tau " << tau << " T " << T << " se " << se << " Haff " << haff << " corrected " << corrected);
    CHECK(std::abs(T / corrected - 1) < 4 * se / T + 2e-3);
    // And the plain Gaussian Haff law holds to the size of the correction: 2 * 3|a2|/16 = 0.55%, plus statistics.
    CHECK(std::abs(T / haff - 1) < 2 * 3 * std::abs(a2) / 16 + 4 * se / T + 2e-3);
    CHECK(row[3] == 0.0);  // smooth: no rotation ever produced
  }
}

TEST_CASE("elastic perfectly rough spheres conserve energy and reach equipartition") {
  DsmcParams p;
  p.N = 20000;
  p.material = material(1.0, infinity, 1.0);
  p.seed = 3;
  Dsmc d(p);
  const double E0 = d.energy();
  d.run_to_tau(40.0);  // 30 collisions per particle
  // Energy: conserved by the rule to rounding; 3e5 collisions and rescalings, each exact to ~1e-16.
  CHECK(std::abs(d.energy() / E0 - 1) < 1e-11);
  CHECK(std::abs(d.energy_change_bookkept()) < 1e-11 * E0);
  // Equipartition: T + R = 1 (energy) and T = R; fluctuations of T about 1/2 are ~ sqrt(2/(3N)) / 2 = 0.3%,
  // and the relaxation time is ~ 1 collision per particle (e^-30 left): 2% is many sd.
  CHECK(d.T_tr() == Approx(0.5).epsilon(0.02));
  CHECK(d.T_rot() == Approx(0.5).epsilon(0.02));
  // T + R is the energy per particle up to the mean spin, which is not conserved (only total angular momentum,
  // including the orbital part that the homogeneous gas does not carry): its square is ~ R/N = 2.5e-5 relative.
  CHECK(d.T_tr() + d.T_rot() == Approx(1.0).epsilon(1e-4));
}

TEST_CASE("initial slopes from a Maxwellian agree with the closed-form rates of Eq. (18)") {
  // Fig. 2 material from rest and from R0 = 1, and a beta_min floor (Fig. 10 style) with mu = 0.2, R0 = 0.5.
  Material floor = material(0.8, 0.2, 0.6);
  floor.beta_min = 0.2;
  const std::pair<Material, double> cases[] = {
      {material(0.9, 0.5, 0.5), 0.0}, {material(0.9, 0.5, 0.5), 1.0}, {floor, 0.5}};
  for (const auto& [m, R0] : cases) {
    DsmcParams p;
    p.N = 20000;
    p.material = m;
    p.R0 = R0;
    p.seed = 17;
    const double tau1 = 0.2;
    SeriesOptions o = grid(tau1, 1, tau1);
    const auto res = run_dsmc_replicas(p, o, 16, 1);
    const auto mean = replica_means(res);
    const auto& last = mean.back();
    REQUIRE(last[0] == tau1);
    const double sT = (last[1] - 1.0) / tau1, sT_se = last[2] / tau1;
    const double sR = (last[3] - R0) / tau1, sR_se = last[4] / tau1;
    // Gaussian closure: exact at the Maxwellian start; a2 of the DSMC grows only at O(tau) from 0.
    const ReducedRates r = hcs_reduced_rates(m, R0 / m.q);
    // The chord over [0, tau1] differs from the tangent by tau1/2 * d2T/dtau2 (4-6% here: the rotational rates
    // change fast while R relaxes); we compare with the chord of the integrated closed form (cool()), which
    // removes that curvature but keeps the closed-form rates as the only input.
    const std::vector<double> taus{0.0, tau1};
    CoolingOptions co;
    const auto th = cool(m, 1.0, R0, taus, co);
    const double cT = (th.points[1].T - 1.0) / tau1, cR = (th.points[1].R - R0) / tau1;
    INFO("R0 " << R0 << " DSMC dT " << sT << " +- " << sT_se << " dR " << sR << " +- " << sR_se << " closed a_T "
               << r.trans << " a_R " << r.rot << " chord " << cT << " " << cR);
    // 4 standard errors (16 replicas) plus 0.5% of the slope for the O(tau1) growth of non-Gaussianity.
    CHECK(std::abs(sT - cT) < 4 * sT_se + 5e-3 * std::abs(cT));
    CHECK(std::abs(sR - cR) < 4 * sR_se + 5e-3 * std::abs(cR));
    // The tangent itself: the chord must lie between the rates at tau = 0 and those of cool() at tau1 (the rates
    // are monotonic over this short interval), a check of the curvature argument.
    const HcsRates r1 = hcs_rates(m, th.points[1].T, th.points[1].R);
    const auto between = [](double x, double a, double b, double slack) {
      return x >= std::min(a, b) - slack && x <= std::max(a, b) + slack;
    };
    CHECK(between(sT, r.trans, r1.dT_dtau, 4 * sT_se));
    CHECK(between(sR, r.rot, r1.dR_dtau, 4 * sR_se));
  }
}

TEST_CASE("the Fig. 2 scene follows the theory's cooling curve") {
  const Material m = material(0.9, 0.5, 0.5);
  DsmcParams p;
  p.N = 20000;
  p.material = m;
  p.seed = 23;
  const auto res = run_dsmc_replicas(p, grid(1000.0, 1, 1.0), 2, 1);
  const auto mean = replica_means(res);
  std::vector<double> taus;
  for (const auto& row : mean) taus.push_back(row[0]);
  CoolingOptions co;
  const auto th = cool(m, 1.0, 0.0, taus, co);
  for (std::size_t k = 1; k < mean.size(); ++k) {
    const double T = mean[k][1], R = mean[k][3];
    INFO("tau " << taus[k] << " DSMC T " << T << " R " << R << " theory T " << th.points[k].T << " R "
                << th.points[k].R);
    // Tolerances: the Gaussian closure (Eq. (15)) neglects the non-Gaussian parts of the HCS distribution: the
    // Sonine coefficients of rough spheres (a20, a02 and the translation-rotation correlation a11 ~ <v^2 w^2>) are
    // of order 1e-2..1e-1 (Santos, Kremer & Garzo, PRE 81, 031304 (2010); Brilliantov et al., PRL 98, 128001
    // (2007)) and shift the rotational rate, hence R, by several percent; T, set mostly by the normal part, by
    // ~1%. Statistics of 2 x 2e4 particles add ~0.5%. So: T within 2%, R within 6%.
    CHECK(T == Approx(th.points[k].T).epsilon(0.02));
    CHECK(R == Approx(th.points[k].R).epsilon(0.06));
  }
}

TEST_CASE("determinism: same seed gives identical series whatever the thread count") {
  DsmcParams p;
  p.N = 2000;
  p.material = material(0.8, 0.3, 0.4);
  p.cohesion.kappa = 0.1;
  p.seed = 9;
  const SeriesOptions o = grid(50.0, 5, 0.1);
  const auto a = run_dsmc_replicas(p, o, 3, 1);
  const auto b = run_dsmc_replicas(p, o, 3, 2);
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    REQUIRE(a[k].rows.size() == b[k].rows.size());
    for (std::size_t i = 0; i < a[k].rows.size(); ++i) {
      CHECK(a[k].rows[i].T == b[k].rows[i].T);
      CHECK(a[k].rows[i].R == b[k].rows[i].R);
      CHECK(a[k].rows[i].collisions_per_particle == b[k].rows[i].collisions_per_particle);
    }
  }
  // Different replicas (streams) differ.
  CHECK(a[0].rows.back().T != a[1].rows.back().T);
}

TEST_CASE("momentum stays zero to rounding over six decades of cooling") {
  DsmcParams p;
  p.N = 5000;
  p.material = material(0.7, 0.4, 0.3);
  p.seed = 2;
  Dsmc d(p);
  d.run_to_tau(1e6);
  // Haff-like cooling over 6 decades: T ~ 1e-9 and the scale S ~ 3e4; the momentum relative to the thermal
  // momentum sqrt(N 2E) is rounding: ~ sqrt(collisions) * 1e-16 ~ 1e-13.
  const double rel = d.momentum().norm() / std::sqrt(static_cast<double>(p.N) * 2 * d.energy());
  CHECK(rel < 1e-10);
  CHECK(d.T_tr() < 1e-6);
  CHECK(d.scale() > 1e3);
}

TEST_CASE("bad parameters are rejected") {
  DsmcParams p;
  p.N = 1;
  CHECK_THROWS_AS(Dsmc(p), InvalidParameter);
  p.N = 2;  // the spin difference of two equal spheres is conserved by their collisions (next test)
  CHECK_THROWS_WITH(Dsmc(p), Catch::Contains("N = 2") && Catch::Contains(">= 3"));
  p.N = 10;
  p.R0 = -1;
  CHECK_THROWS_AS(Dsmc(p), InvalidParameter);
  p.R0 = 0;
  p.material.eps = 1.5;
  CHECK_THROWS_AS(Dsmc(p), InvalidParameter);
  p.material.eps = 0.9;
  CHECK_THROWS_AS(run_dsmc_replicas(p, grid(1.0), 0), InvalidParameter);
  CHECK_THROWS_AS(run_dsmc(p, grid(0.0)), InvalidParameter);
}

TEST_CASE("cohesion: the kappa conversion with the scale makes rescaling invisible") {
  // Without rescaling (epoch huge: S stays 1, kappa is used in physical units as given) and with rescaling every
  // collision per particle (kappa_sim = S^(6/5) kappa, S ~ 7 at tau = 100) the physics must be the same.
  // mu = 0.1: sliding contacts dominate, where Eq. (31)'s kappa |g_n|^(-1/5) outweighs (1 + eps)|g_n|.
  auto run = [](double epoch, double kappa) {
    DsmcParams p;
    p.N = 10000;
    p.material = material(0.9, 0.1, 0.5);
    p.cohesion.kappa = kappa;
    p.epoch = epoch;
    p.seed = 31;
    return replica_means(run_dsmc_replicas(p, grid(100.0, 1, 100.0), 8, 1)).back();
  };
  const auto a = run(1.0, 0.3), b = run(1e6, 0.3);
  INFO("rescaled T " << a[1] << " +- " << a[2] << " R " << a[3] << " +- " << a[4] << "; unscaled T " << b[1]
                     << " +- " << b[2] << " R " << b[3] << " +- " << b[4]);
  // 4 combined standard errors (8 replicas each; se ~ 0.3% of T). Sensitivity: kappa 0.45 instead of 0.3 (what
  // a conversion with S^1 instead of S^(6/5) would roughly amount to at S ~ 7) lowers T at tau = 100 by 10%.
  CHECK(std::abs(a[1] - b[1]) < 4 * std::hypot(a[2], b[2]));
  CHECK(std::abs(a[3] - b[3]) < 4 * std::hypot(a[4], b[4]));
  // And cohesion matters here at all: without it T is 28% higher (measured 0.0292 vs 0.0229).
  CHECK(a[1] < 0.9 * run(1.0, 0.0)[1]);
}

TEST_CASE("snapshots are written in the sim/snapshot.hpp format and read back") {
  namespace fs = std::filesystem;
  const fs::path dir = test::fresh_dir("dsmc_snapshots");
  DsmcParams p;
  p.N = 500;
  p.material = material(0.9, 0.5, 0.5);
  p.seed = 4;
  SeriesOptions o = grid(30.0, 1, 1.0);
  o.snapshot_tau = {5.0, 30.0};
  o.dir = dir.string();
  const RunResult r = run_dsmc(p, o);
  REQUIRE(r.snapshots.size() == 2);
  const Snapshot s = read_snapshot(r.snapshots[1]);
  CHECK(s.N == 500);
  CHECK(s.tau == 30.0);
  CHECK(s.seed == 4);
  // The header's temperatures are those of the series row at tau = 30, and they follow from the arrays.
  CHECK(s.T_tr == r.rows.back().T);
  double m[3] = {0, 0, 0}, t = 0;
  for (std::size_t i = 0; i < s.N; ++i)
    for (int d = 0; d < 3; ++d) m[d] += s.v_phys(i, d) / 500.0;
  for (std::size_t i = 0; i < s.N; ++i)
    for (int d = 0; d < 3; ++d) t += (s.v_phys(i, d) - m[d]) * (s.v_phys(i, d) - m[d]) / 1500.0;
  CHECK(t == Approx(s.T_tr).epsilon(1e-12));
  fs::remove_all(dir);
}

// Grouped pairing (docs/dsmc.md, "Grouped pairing"): the uniform pairing is the independent route, with error bars
// over replicas; the analytic collision rate and Haff's law are the others.
namespace {
struct Stat {
  double mean = 0, se = 0;
};
Stat stat(const std::vector<double>& x) {
  double m = 0, s = 0;
  for (double y : x) m += y / static_cast<double>(x.size());
  for (double y : x) s += (y - m) * (y - m);
  return {m, std::sqrt(s / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()))};
}
// Fourth over squared second moment of the 3N components of a (engine units: the scale cancels).
double kurtosis(const std::vector<double>& a) {
  double m2 = 0, m4 = 0;
  for (double x : a) {
    m2 += x * x;
    m4 += x * x * x * x;
  }
  m2 /= static_cast<double>(a.size());
  m4 /= static_cast<double>(a.size());
  return m4 / (m2 * m2);
}
struct Ensemble {
  Stat T, R, kv, kw, cpp;
};
Ensemble ensemble(DsmcParams p, double tau, int replicas) {
  std::vector<double> T, R, kv, kw, cpp;
  for (int k = 0; k < replicas; ++k) {
    p.stream = static_cast<std::uint64_t>(k);
    Dsmc d(p);
    d.run_to_tau(tau);
    T.push_back(d.T_tr());
    R.push_back(d.T_rot());
    kv.push_back(kurtosis(d.v()));
    kw.push_back(kurtosis(d.w()));
    cpp.push_back(2.0 * static_cast<double>(d.collisions()) / static_cast<double>(p.N));
  }
  return {stat(T), stat(R), stat(kv), stat(kw), stat(cpp)};
}
bool agree(Stat a, Stat b, double n_se = 4) { return std::abs(a.mean - b.mean) < n_se * std::hypot(a.se, b.se); }
DsmcParams grouped(DsmcParams p, double group, double regroup) {
  p.pairing = DsmcPairing::grouped;
  p.group = group;
  p.regroup = regroup;
  return p;
}
}  // namespace

TEST_CASE("grouped pairing: Haff's law with the Sonine correction, as the uniform pairing") {
  const double eps = 0.9;
  DsmcParams p;
  p.N = 20000;
  p.material = material(eps, 0.0, 0.5);
  p.seed = 5;
  const auto res = run_dsmc_replicas(grouped(p, 512, 1.0), grid(1000.0, 2, 10.0), 4, 1);
  const double a2 = sonine_a2(eps);
  for (const auto& row : replica_means(res)) {
    const double tau = row[0], T = row[1], se = row[2];
    if (tau < 100) continue;
    const double corrected = std::pow(1 + (1 + 3 * a2 / 16) * (1 - eps * eps) * tau / 8, -2);
    INFO("tau " << tau << " T " << T << " se " << se << " corrected Haff " << corrected);
    // The tolerance of the uniform test (4 se plus 0.2% for O(a2^2) and the transient).
    CHECK(std::abs(T / corrected - 1) < 4 * se / T + 2e-3);
  }
}

TEST_CASE("grouped pairing: energy conservation and equipartition of elastic perfectly rough spheres") {
  DsmcParams p;
  p.N = 20000;
  p.material = material(1.0, infinity, 1.0);
  p.seed = 3;
  Dsmc d(grouped(p, 1000, 1.0));
  const double E0 = d.energy();
  const Vec3 P0 = d.momentum();
  d.run_to_tau(40.0);
  // The re-draws move particles in memory and must change nothing: energy and momentum to rounding.
  CHECK(std::abs(d.energy() / E0 - 1) < 1e-11);
  CHECK((d.momentum() - P0).norm() < 1e-10 * std::sqrt(static_cast<double>(p.N) * 2 * E0));
  CHECK(d.T_tr() == Approx(0.5).epsilon(0.02));
  CHECK(d.T_rot() == Approx(0.5).epsilon(0.02));
}

TEST_CASE("grouped pairing agrees with the uniform pairing and the Gaussian theory (Fig. 2 scene)") {
  // 8 replicas of 2e4 each; tau = 30 is ~ 12 collisions per particle, when the spin distribution has become
  // non-Gaussian (kurtosis of w ~ 3.4), so the fourth moments test more than the temperatures. Groups of 256
  // re-drawn every collision per particle, and of 4096 every 2: smaller and longer-lived groups than the default.
  const Material m = material(0.9, 0.5, 0.5);
  DsmcParams p;
  p.N = 20000;
  p.material = m;
  p.seed = 41;
  const double tau = 30;
  const Ensemble u = ensemble(p, tau, 8);
  CoolingOptions co;
  const auto th = cool(m, 1.0, 0.0, std::vector<double>{0.0, tau}, co);
  for (const auto& [group, regroup] : {std::pair{256.0, 1.0}, std::pair{4096.0, 2.0}}) {
    const Ensemble g = ensemble(grouped(p, group, regroup), tau, 8);
    INFO("group " << group << " regroup " << regroup << ": T " << g.T.mean << " +- " << g.T.se << " vs "
                  << u.T.mean << " +- " << u.T.se << "; R " << g.R.mean << " +- " << g.R.se << " vs " << u.R.mean
                  << " +- " << u.R.se << "; kurtosis v " << g.kv.mean << " +- " << g.kv.se << " vs " << u.kv.mean
                  << " +- " << u.kv.se << "; w " << g.kw.mean << " +- " << g.kw.se << " vs " << u.kw.mean
                  << " +- " << u.kw.se << "; collisions per particle " << g.cpp.mean << " vs " << u.cpp.mean);
    CHECK(agree(g.T, u.T));
    CHECK(agree(g.R, u.R));
    CHECK(agree(g.kv, u.kv));
    CHECK(agree(g.kw, u.kw));
    CHECK(agree(g.cpp, u.cpp));
    // And the Gaussian theory within the tolerances of the uniform pairing's test (T 2%, R 6%: closure error).
    CHECK(g.T.mean == Approx(th.points[1].T).epsilon(0.02));
    CHECK(g.R.mean == Approx(th.points[1].R).epsilon(0.06));
  }
}

TEST_CASE("grouped pairing: determinism across thread counts, and bad group parameters") {
  DsmcParams p;
  p.N = 3000;
  p.material = material(0.8, 0.3, 0.4);
  p.seed = 9;
  const SeriesOptions o = grid(20.0, 5, 0.1);
  const auto a = run_dsmc_replicas(grouped(p, 100, 0.3), o, 3, 1);
  const auto b = run_dsmc_replicas(grouped(p, 100, 0.3), o, 3, 2);
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < a[k].rows.size(); ++i) CHECK(a[k].rows[i].T == b[k].rows[i].T);
  for (const auto& [group, regroup] : {std::pair{63.0, 1.0}, std::pair{2e9, 1.0}, std::pair{1000.0, 0.0},
                                       std::pair{1000.0, 101.0}, std::pair{double(NAN), 1.0}, std::pair{1000.0, double(NAN)}}) {
    INFO("group " << group << " regroup " << regroup);
    CHECK_THROWS_AS(Dsmc(grouped(p, group, regroup)), InvalidParameter);
  }
  std::string message;
  try {
    Dsmc d(grouped(p, 10, 1.0));
  } catch (const InvalidParameter& e) {
    message = e.what();
  }
  CHECK(message.find("group = 10 is out of range") != std::string::npos);
  CHECK(message.find("[64, ") != std::string::npos);
  // A group larger than N is one group: allowed.
  CHECK_NOTHROW(Dsmc(grouped(p, 1e6, 1.0)));
}

TEST_CASE("grouped pairing: snapshots list the particles in their own numbering") {
  // Smooth spheres never change their spins, so particle k's spin at the end is its spin at the start: a
  // snapshot after many re-draws (which move the particles in memory) must give row k the initial spin of k.
  DsmcParams p;
  p.N = 5000;
  p.material = material(0.9, 0.0, 0.5);
  p.R0 = 1.0;
  p.seed = 8;
  // The start is that of the uniform pairing with the same seed, numbered 0..N-1 (the grouped engine has already
  // made its first re-draw when constructed).
  const Dsmc start(p);
  const std::vector<double> w0 = start.w();
  const double S0 = start.scale();
  Dsmc d(grouped(p, 200, 0.5));
  d.run_to_tau(10.0);
  REQUIRE(d.regroupings() > 10);
  const Snapshot s = d.snapshot();
  CHECK(d.w() != w0);  // the memory order has changed
  double worst = 0;
  for (std::size_t k = 0; k < w0.size(); ++k)
    worst = std::max(worst, std::abs(s.w[k] / s.scale - w0[k] / S0) / (std::abs(w0[k] / S0) + 1e-300));
  CHECK(worst < 1e-12);
}
