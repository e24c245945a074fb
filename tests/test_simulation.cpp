// The event-driven engine: conservation laws, Enskog's collision frequency, equipartition, Haff's law,
// collapse detection and the t_c model, queue independence, bad input. Reference values come from
// conservation laws and kinetic theory, never from earlier output of this code.
#include "roughcool/sim/simulation.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace roughcool;
using namespace roughcool::sim;

namespace {
Material elastic_smooth() { return {1.0, 0.0, 1.0, -1.0, 0.4}; }
Material elastic_rough() { return {1.0, infinity, 1.0, -1.0, 0.4}; }
}  // namespace

TEST_CASE("simulation: elastic smooth spheres conserve energy and momentum over 1e6 collisions, no overlaps") {
  Params p;
  p.N = 1000;  // small N keeps the test fast; the collision count is what matters for round-off growth
  p.material = elastic_smooth();
  p.equilibration = 0;
  p.seed = 7;
  Simulation s(p);
  s.equilibrate();  // switch only: T_tr = 1
  const double E0 = s.energy();
  REQUIRE(E0 == Approx(1.5 * 1000).epsilon(1e-12));
  std::uint64_t done = 0;
  double dmin = 1e300;
  while (s.collisions() < 1000000) {
    s.advance(infinity, 1000000 - s.collisions());
    const InvariantReport r = s.check_invariants();  // at every synchronisation point
    dmin = std::min(dmin, r.min_distance);
    REQUIRE(r.ok());
    ++done;
  }
  CHECK(done > 10);
  // Round-off of 1e6 collisions at ~1e-16 each random-walks to ~1e-13; the bound is 1e-10.
  CHECK(std::abs(s.energy() - E0) / E0 < 1e-10);
  // Momentum: started at 0 to rounding; relative to sqrt(N * 2E) (the size of a single-particle momentum sum).
  CHECK(s.momentum().norm() / std::sqrt(1000 * 2 * E0) < 1e-12);
  // Overlap tolerance 1e-9: lazily advanced positions carry ~1e-15 rounding; a missed collision gives O(1e-2).
  CHECK(dmin > 1.0 - 1e-9);
}

TEST_CASE("simulation: collision frequency at phi = 0.101 matches Enskog with Carnahan-Starling") {
  // Enskog: omega_E = 4 sqrt(pi) n a^2 g(a) sqrt(T/m) collisions per particle and unit time; with
  // tau = nu sqrt(T) t, nu = (16/3) sqrt(pi) n a^2 g(a), this is 3/4 collisions per particle per unit tau at T = 1.
  // In elastic equilibrium positions and velocities are uncorrelated, so the measured rate equals Enskog's with the
  // true contact value; Carnahan-Starling is accurate to ~0.2% at phi = 0.1 and finite-N corrections are O(1/N).
  // Statistics: ~4e5 collisions give ~0.3% (1/sqrt(C) times a correlation factor < 2). Tolerance 1.5%.
  Params p;
  p.N = 2000;
  p.phi = 0.101;
  p.material = elastic_smooth();
  p.equilibration = 50;  // melts the lattice (contact value relaxes within a few collisions per particle)
  p.seed = 11;
  Simulation s(p);
  s.equilibrate();
  const double tau_run = 267.0;  // ~400 collisions per particle
  s.run_to_tau(tau_run);
  const Observables o = s.observe();
  CHECK(o.T_tr == Approx(1.0).epsilon(1e-10));  // elastic smooth: T_tr conserved exactly
  const double rate = o.collisions_per_particle / tau_run;
  CHECK(rate == Approx(0.75).epsilon(0.015));
}

TEST_CASE("simulation: elastic perfectly rough spheres equipartition T_rot -> T_tr") {
  // beta0 = 1, mu = inf, eps = 1 conserves energy; equilibrium has T_rot = T_tr = E/(3N) with E = 3N/2 (R(0) = 0).
  // Fluctuations: per sample sqrt(2/(3N)) = 2.6% for N = 1000; averaging 60 samples 1 tau apart (~0.75 collisions
  // per particle, correlation time ~1 collision) gives ~0.5% on the ratio. Tolerance 2% (~4 sigma).
  Params p;
  p.N = 1000;
  p.material = elastic_rough();
  p.equilibration = 20;
  p.seed = 3;
  Simulation s(p);
  s.equilibrate();
  const double E0 = s.energy();
  s.run_to_tau(20.0);  // relaxation of T_rot takes a few collisions per particle
  double st = 0, sr = 0;
  for (int k = 1; k <= 60; ++k) {
    s.run_to_tau(20.0 + k);
    const Observables o = s.observe();
    st += o.T_tr;
    sr += o.T_rot;
  }
  CHECK(sr / st == Approx(1.0).epsilon(0.02));
  CHECK(st / 60 == Approx(0.5).epsilon(0.02));
  CHECK(std::abs(s.energy() - E0) / E0 < 1e-10);
  CHECK(s.check_invariants().ok());
}

TEST_CASE("simulation: smooth inelastic spheres follow Haff's law before clustering") {
  // Haff: dT/dtau = -(1-eps^2)/4 T^(3/2)  =>  T = (1 + (1-eps^2) tau / 8)^(-2) (spec, Symbols and units).
  // Corrections: the non-Gaussian a2 of the homogeneous cooling state (van Noije & Ernst 1998, Granular Matter 1,
  // 57: |a2| < 0.01 at eps >= 0.9) changes the rate by 3 a2/16 < 0.2%; fluctuations of T for N = 3250 are ~1%.
  // The shearing instability grows on a time scale ~ 1/(1-eps^2): eps = 0.95 keeps the gas homogeneous up to
  // (1-eps^2) tau ~ 10 in this box (at eps = 0.9, tau = 60 the measured T already exceeds Haff by 3%: flow
  // energy). Tolerance 2.5%. tau = 150 lies past the first velocity rescaling (T < 1/4).
  Params p;
  p.N = 3250;
  p.material = {0.95, 0.0, 0.5, -1.0, 0.4};  // mu = 0: smooth
  p.seed = 5;
  Simulation s(p);
  s.equilibrate();
  for (double tau : {1.0, 3.0, 10.0, 30.0, 100.0, 150.0}) {
    s.run_to_tau(tau);
    const double haff = std::pow(1.0 + (1.0 - 0.95 * 0.95) * tau / 8.0, -2.0);
    INFO("tau = " << tau << " T = " << s.observe().T_tr << " Haff " << haff);
    CHECK(s.observe().T_tr == Approx(haff).epsilon(0.025));
    CHECK(s.observe().T_rot == 0.0);  // smooth spheres never spin up
  }
  CHECK(s.scale() > 1.5);  // the rescaling was exercised
  const InvariantReport r = s.check_invariants();
  CHECK(r.ok());
}

TEST_CASE("simulation: calendar queue and binary heap give bit-identical trajectories") {
  // Both queues return the exact minimum (time, index), so the event sequence cannot depend on the queue.
  Params p;
  p.N = 800;
  p.material = {0.8, 0.3, 0.4, -1.0, 0.4};
  p.equilibration = 20;
  p.seed = 9;
  Simulation a(p);
  p.queue = QueueKind::binary_heap;
  Simulation b(p);
  a.equilibrate();
  b.equilibrate();
  a.run_to_tau(30.0);
  b.run_to_tau(30.0);
  std::vector<double> va, wa, vb, wb;
  a.velocities(va, wa);
  b.velocities(vb, wb);
  CHECK(a.collisions() == b.collisions());
  CHECK(va == vb);
  CHECK(wa == wb);
}

TEST_CASE("simulation: rescaling keeps physical temperatures; cumulative scale grows as the gas cools") {
  Params p;
  p.N = 1000;
  p.material = {0.7, infinity, 0.5, -1.0, 0.4};
  p.tc = 1e-3;
  p.equilibration = 20;
  Simulation s(p);
  s.equilibrate();
  s.run_to_tau(300.0);
  // Independent check of the bookkeeping: the physical energy equals the sum of physical temperatures.
  const Observables o = s.observe();
  CHECK(s.scale() > 2.0);
  CHECK(s.energy() == Approx(1.5 * 1000 * (o.T_tr + o.T_rot)).epsilon(1e-3));  // mean velocities ~ 0
  CHECK(s.check_invariants().ok());
}

TEST_CASE("simulation: inelastic collapse is detected; the t_c model prevents it") {
  // eps = 0.05 smooth spheres collapse within tau < 1 (McNamara & Young 1994: the collapse needs eps below a
  // threshold that grows with density); with t_c = 1e-3 the same run cools on through Haff's regime.
  Params p;
  p.N = 1000;
  p.material = {0.05, 0.0, 0.5, -1.0, 0.4};
  p.seed = 1;
  {
    Simulation s(p);
    s.equilibrate();
    CHECK_THROWS_AS(s.run_to_tau(1e3), CollapseDetected);
  }
  p.tc = 1e-3;
  Simulation s(p);
  s.equilibrate();
  CHECK_NOTHROW(s.run_to_tau(1e3));
  CHECK(s.tc_elastic_collisions() > 0);
  CHECK(s.observe().collisions_per_particle > 25);  // Haff: 6 ln(1 + 1000/8) ~ 29 collisions per particle
  CHECK(s.check_invariants().ok());
}

TEST_CASE("simulation: bad parameters are rejected with InvalidParameter") {
  Params p;
  p.N = 1;
  CHECK_THROWS_AS(validate(p), InvalidParameter);
  p = Params{};
  p.phi = 0;
  CHECK_THROWS_AS(validate(p), InvalidParameter);
  p.phi = 0.6;  // beyond the simple-cubic lattice start (pi/6 = 0.5236 at best)
  CHECK_THROWS_AS(validate(p), InvalidParameter);
  p = Params{};
  p.tc = -1;
  CHECK_THROWS_AS(validate(p), InvalidParameter);
  p = Params{};
  p.N = 4;  // box narrower than 3 diameters at phi = 0.101
  CHECK_THROWS_AS(validate(p), InvalidParameter);
  p = Params{};
  p.material.eps = 1.5;
  CHECK_THROWS_AS(Simulation(p), InvalidParameter);
  CHECK(max_lattice_phi(3250) < std::numbers::pi / 6);
  CHECK(max_lattice_phi(3250) > 0.101);
}

TEST_CASE("simulation: the cohesion conversion kappa_sim = kappa S^(6/5) makes the rule scale invariant") {
  // The engine runs on v_sim = S v_phys and hands the rule kappa S^(6/5) (docs/sim.md, Units). Check the law it
  // relies on: applying the scaled rule to scaled velocities gives the scaled outcome of the physical collision.
  const Material m{0.8, 0.3, 0.4, -0.5, 0.4};
  const double kappa = 0.7, S = 37.0;
  const CollisionRule phys(m, Cohesion{kappa}), scaled(m, Cohesion{kappa * std::pow(S, 1.2)});
  const Vec3 n(0, 0, 1);
  // Grazing contact: g_n = -0.1, |g_t| ~ 2, on the sliding branch where kappa |g_n|^(-1/5) dominates.
  PairState a{Vec3(2.0, 0.1, -0.05), Vec3(0.0, 0.0, 0.05), Vec3(0.1, -0.2, 0.3), Vec3(0.0, 0.1, -0.1)};
  PairState b{S * a.v1, S * a.v2, S * a.w1, S * a.w2};
  const auto oa = phys.apply(a, n);
  const auto ob = scaled.apply(b, n);
  CHECK(oa.sliding);  // the cohesion term matters on this contact
  CHECK(oa.eta != Approx(CollisionRule(m).eta(0.1, oa.g_t)));
  CHECK(ob.beta == Approx(oa.beta).epsilon(1e-12));
  CHECK((b.v1 / S - a.v1).norm() < 1e-12);
  CHECK((b.w2 / S - a.w2).norm() < 1e-12);
}
