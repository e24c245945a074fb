// Tests of the first Sonine theory of the HCS for the Walton rule (sonine.hpp). The independent routes:
// the closed form of Eq. (18) (the Maxwellian limit), the published smooth-sphere cumulant of van Noije & Ernst,
// a Monte Carlo of the raw collision rule (CollisionRule::apply) with Sonine weights, the equilibrium of elastic
// rough spheres, conservation of energy and the Gaussian theory's phases. See docs/sonine.md for which published
// constant-beta values could and could not be checked.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/random.hpp"
#include "roughcool/theory/sonine.hpp"

using namespace roughcool;

namespace {

Material material(double eps, double mu, double beta0, double beta_min = -1.0, double q = 0.4) {
  Material m;
  m.eps = eps;
  m.mu = mu;
  m.beta0 = beta0;
  m.beta_min = beta_min;
  m.q = q;
  return m;
}

// Monte Carlo of the raw rule: the rates of v^2, omega^2, v^4, omega^4, v^2 omega^2 of sphere 1 per unit tau at
// T = 1, R = q alpha, with the Sonine weights (1 and the polynomials of a20, a02, a11, both spheres summed), n = z.
struct McMoments {
  double mean[5][4] = {}, se[5][4] = {};
};
McMoments monte_carlo(const Material& m, double alpha, long n, std::uint64_t seed) {
  const CollisionRule rule(m);
  RandomStream rng(seed, 0);
  const double sw = 2.0 * std::sqrt(alpha);  // spin component standard deviation sqrt(4 R / q)
  double s1[5][4] = {}, s2[5][4] = {};
  const Vec3 nz(0, 0, 1);
  auto S1 = [](double x) { return 1.5 - x; };
  auto S2 = [](double x) { return 15.0 / 8.0 - 2.5 * x + 0.5 * x * x; };
  for (long i = 0; i < n; ++i) {
    PairState p;
    for (int k = 0; k < 3; ++k) {
      p.v1[k] = rng.normal();
      p.v2[k] = rng.normal();
      p.w1[k] = sw * rng.normal();
      p.w2[k] = sw * rng.normal();
    }
    const double gn = p.v1.z() - p.v2.z();
    double x[5][4] = {};
    if (gn < 0) {
      const double c1 = 0.5 * p.v1.squaredNorm(), c2 = 0.5 * p.v2.squaredNorm();
      const double w1 = 0.5 * p.w1.squaredNorm() / (sw * sw), w2 = 0.5 * p.w2.squaredNorm() / (sw * sw);
      const double W[4] = {1.0, S2(c1) + S2(c2), S2(w1) + S2(w2), S1(c1) * S1(w1) + S1(c2) * S1(w2)};
      const double v2b = p.v1.squaredNorm(), w2b = p.w1.squaredNorm();
      PairState after = p;
      rule.apply(after, nz);
      const double v2a = after.v1.squaredNorm(), w2a = after.w1.squaredNorm();
      const double d[5] = {v2a - v2b, w2a - w2b, v2a * v2a - v2b * v2b, w2a * w2a - w2b * w2b, v2a * w2a - v2b * w2b};
      for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 4; ++j) x[k][j] = -gn * d[k] * W[j];
    }
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 4; ++j) {
        s1[k][j] += x[k][j];
        s2[k][j] += x[k][j] * x[k][j];
      }
  }
  McMoments r;
  const double pre = 3.0 * std::sqrt(M_PI) / 4.0;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 4; ++j) {
      const double mean = s1[k][j] / n, var = s2[k][j] / n - mean * mean;
      r.mean[k][j] = pre * mean;
      r.se[k][j] = pre * std::sqrt(var / n);
    }
  return r;
}

// van Noije & Ernst, Granular Matter 1, 57 (1998): the linearised first Sonine coefficient of smooth inelastic hard
// spheres in the HCS, a2 = 16 (1-e)(1-2e^2) / (9 + 24 d - e (41 - 8 d) + 30 e^2 (1 - e)), here d = 3.
double van_noije_ernst_a2(double e) {
  return 16.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / (81.0 - 17.0 * e + 30.0 * e * e * (1.0 - e));
}

}  // namespace

TEST_CASE("at a = 0 the moments give the rates of Eq. (18) in closed form, for Coulomb friction, floors and mu = inf") {
  const std::vector<Material> ms{material(0.9, 0.5, 0.5), material(0.87, 0.25, 0.43), material(0.5, 0.1, 0.9),
                                 material(0.7, infinity, -0.3), material(0.95, 2.0, 0.2, -0.4),
                                 material(0.3, 0.05, 1.0, -1.0, 0.1), material(1.0, 0.3, 1.0)};
  for (const Material& m : ms)
    for (double alpha : {0.0, 1e-3, 0.3, 1.0, 7.0, 1e4}) {
      if (alpha == 0.0) continue;  // rho_R / alpha below needs alpha > 0; alpha = 0 is checked through J_w2
      const SonineMoments mo = sonine_moments(m, alpha);
      const SonineFlow f = sonine_flow(mo, m.q, {});
      const ReducedRates r = hcs_reduced_rates(m, alpha);
      const double scale = std::abs(r.trans) + std::abs(r.rot) + 1e-3;
      CAPTURE(m.eps, m.mu, m.beta0, m.beta_min, m.q, alpha, f.rho_T, r.trans, f.rho_R, r.rot);
      CHECK(std::abs(f.rho_T - r.trans) <= 1e-11 * scale);
      CHECK(std::abs(f.rho_R - r.rot) <= 1e-11 * scale);
    }
}

TEST_CASE("the collisional moments agree with a Monte Carlo of the raw Walton rule within 5 standard errors") {
  // Constant beta, the Fig. 2 and Fig. 8 materials, a floor, and an equipartition far from the stationary ratio.
  struct Case {
    Material m;
    double alpha;
  };
  const std::vector<Case> cases{{material(0.7, infinity, 0.4), 1.3},
                                {material(0.9, 0.5, 0.5), 2.5},
                                {material(0.87, 0.25, 0.43), 0.4},
                                {material(0.8, 0.3, 0.6, -0.5), 1.0}};
  std::uint64_t seed = 20261219;
  for (const Case& c : cases) {
    const SonineMoments mo = sonine_moments(c.m, c.alpha);
    const McMoments mc = monte_carlo(c.m, c.alpha, 1'000'000, seed++);
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 4; ++j) {
        CAPTURE(c.m.eps, c.m.mu, c.m.beta0, c.m.beta_min, c.alpha, k, j, mo.J[k][j], mc.mean[k][j], mc.se[k][j]);
        CHECK(std::abs(mo.J[k][j] - mc.mean[k][j]) <= 5.0 * mc.se[k][j] + 1e-12);
      }
  }
}

TEST_CASE("smooth spheres (mu = 0): a20 is the van Noije-Ernst value and the spins are said to be undefined") {
  for (double e : {0.2, 0.5, 0.7, 0.9, 0.99}) {
    const SonineStationary st = sonine_stationary(material(e, 0.0, 0.5));
    REQUIRE(st.a20);
    CAPTURE(e, *st.a20, van_noije_ernst_a2(e));
    CHECK(std::abs(*st.a20 - van_noije_ernst_a2(e)) <= 1e-10 * (std::abs(van_noije_ernst_a2(e)) + 1e-3));
    CHECK(!st.theta);
    CHECK(!st.a02);
    CHECK(!st.a11);
    CHECK(st.reason.find("no spin") != std::string::npos);
    // Haff: d ln T/ds = -(1-e^2)/4 (1 + 3 a20 / 16), the smooth-sphere cooling rate with its Sonine correction.
    CHECK(*st.cooling_rate == Approx(0.25 * (1 - e * e) * (1 + 3.0 * *st.a20 / 16.0)).epsilon(1e-10));
  }
}

// Santos, Kremer & dos Santos (2011), abstract: in the homogeneous cooling state "the cumulant directly related to the
// translational velocity differs in the quasi-smooth limit from that of pure smooth spheres" (the limit beta -> -1 at
// constant beta is singular). Here a20 at 1 + beta0 = 0.1, 0.01, 0.001: the steps shrink, and the limit, extrapolated
// as linear in 1 + beta0 (the rest after 0.001 is a ninth of the last step), is not van Noije & Ernst's value.
TEST_CASE("mu = inf, quasi-smooth limit: a20 tends to a value other than the smooth spheres' (SKdS 2011)") {
  for (double e : {0.5, 0.9}) {
    const SonineStationary c = sonine_stationary(material(e, infinity, -0.9));
    const SonineStationary a = sonine_stationary(material(e, infinity, -0.99));
    const SonineStationary b = sonine_stationary(material(e, infinity, -0.999));
    REQUIRE(c.a20);
    REQUIRE(a.a20);
    REQUIRE(b.a20);
    const double smooth = van_noije_ernst_a2(e);
    const double limit = *b.a20 + (*b.a20 - *a.a20) / 9.0;
    CAPTURE(e, *c.a20, *a.a20, *b.a20, limit, smooth);
    CHECK(std::abs(*b.a20 - *a.a20) < std::abs(*a.a20 - *c.a20));
    CHECK(std::abs(limit - smooth) > 0.01);
  }
}

TEST_CASE("elastic perfectly rough spheres reach equipartition with Gaussian statistics") {
  const SonineStationary st = sonine_stationary(material(1.0, infinity, 1.0));
  REQUIRE(st.theta);
  CHECK(*st.theta == Approx(1.0).epsilon(1e-9));
  CHECK(std::abs(*st.a20) < 1e-9);
  CHECK(std::abs(*st.a02) < 1e-9);
  CHECK(std::abs(*st.a11) < 1e-9);
  CHECK(!st.closure_breaks);
}

TEST_CASE("the Gaussian part of the stationary solution is the asymptotic ratio of Eq. (24) and Eq. (23)") {
  for (const Material& m : {material(0.9, infinity, 0.5), material(0.6, infinity, -0.5), material(0.9, 0.5, 0.5),
                            material(0.87, 0.25, 0.43)}) {
    const SonineStationary st = sonine_stationary(m);
    const AsymptoticState as = asymptotic_state(m);
    REQUIRE(st.gaussian_theta);
    REQUIRE(!as.zeros.empty());
    CAPTURE(m.eps, m.mu, m.beta0, *st.gaussian_theta, as.zeros.front().k);
    CHECK(*st.gaussian_theta == Approx(as.zeros.front().k).epsilon(1e-8));
  }
}

TEST_CASE("where the Gaussian theory has no stationary ratio the closure is said to break") {
  // Smooth phase (mu below mu1): the Maxwellian theory's R/T grows without bound; the linearised Sonine equations
  // either have no attracting zero or one with cumulants far beyond the bound.
  const SonineStationary st = sonine_stationary(material(0.9, 1e-4, 0.5));
  CHECK(!st.gaussian_theta);
  CHECK(st.closure_breaks);
  CHECK(!st.closure_reason.empty());
  // Intermediate phase near the fold (mu = 0.12 for eps = 0.9, beta0 = 0.5): the only zero repels.
  const SonineStationary mid = sonine_stationary(material(0.9, 0.12, 0.5));
  CHECK(mid.gaussian_theta);
  CHECK(!mid.theta);
  CHECK(mid.closure_breaks);
  CHECK(mid.reason.find("no stable stationary state") != std::string::npos);
}

TEST_CASE("a stationary state attracts the trajectories: they end on theta and the cumulants") {
  // An independent route to the stationary point: integrating the closure from equipartition with Gaussian
  // statistics. The trajectories keep the products of cumulants that the linearised stationary solution drops, so
  // they agree to O(a^2) only: within max|a|^2 (absolute) for the cumulants and for theta (relative).
  for (const Material& m : {material(0.9, infinity, 0.5), material(0.9, 0.5, 0.5), material(0.8, 1.0, 0.2, -0.3)}) {
    const SonineStationary st = sonine_stationary(m);
    REQUIRE(st.theta);
    REQUIRE(*st.growth_rate < 0);
    const std::vector<double> taus{1e2, 1e3, 1e4};
    const SonineTrajectory tr = sonine_trajectory(m, {}, taus);
    REQUIRE(tr.points.size() == 3);
    const auto& p = tr.points.back();
    const double big = std::max({std::abs(*st.a20), std::abs(*st.a02), std::abs(*st.a11)});
    const double tol = big * big;
    CAPTURE(m.eps, m.mu, m.beta0, p.R / p.T, *st.theta, p.a.a20, *st.a20, p.a.a02, *st.a02, p.a.a11, *st.a11, tol);
    CHECK(std::abs(p.R / p.T / *st.theta - 1) <= tol);
    CHECK(std::abs(p.a.a20 - *st.a20) <= tol);
    CHECK(std::abs(p.a.a02 - *st.a02) <= tol);
    CHECK(std::abs(p.a.a11 - *st.a11) <= tol);
    CHECK(!tr.breakdown_tau);
    // Haff's law with the stationary cooling rate: d ln T/dtau = -zeta sqrt(T), so T^{-1/2} grows by zeta/2 per tau.
    const auto& q = tr.points[1];
    CHECK((1 / std::sqrt(p.T) - 1 / std::sqrt(q.T)) / (p.tau - q.tau) == Approx(0.5 * *st.cooling_rate).epsilon(std::min(0.5, tol + 1e-3)));
  }
}

TEST_CASE("bad input names the parameter") {
  CHECK_THROWS_AS(sonine_moments(material(0.9, 0.5, 0.5), -1.0), InvalidParameter);
  SonineOptions o;
  o.rel_tol = 0;
  CHECK_THROWS_AS(sonine_stationary(material(0.9, 0.5, 0.5), o), InvalidParameter);
  CHECK_THROWS_AS(sonine_stationary(material(1.5, 0.5, 0.5)), InvalidParameter);
  const std::vector<double> taus{1.0, 2.0};
  SonineStart start;
  start.r0 = 0;
  CHECK_THROWS_AS(sonine_trajectory(material(0.9, 0.5, 0.5), start, taus), InvalidParameter);
  start.r0 = 1;
  start.a.a02 = 1.5;
  CHECK_THROWS_AS(sonine_trajectory(material(0.9, 0.5, 0.5), start, taus), InvalidParameter);
  const std::vector<double> backwards{2.0, 1.0};
  CHECK_THROWS_AS(sonine_trajectory(material(0.9, 0.5, 0.5), {}, backwards), InvalidParameter);
}

TEST_CASE("a trajectory stops where a cumulant leaves the bound and says when") {
  // Intermediate phase near the fold: the stationary solution repels and a02 runs away.
  const std::vector<double> taus{1.0, 10.0, 100.0, 1000.0, 10000.0};
  const SonineTrajectory tr = sonine_trajectory(material(0.9, 0.12, 0.5), {}, taus);
  REQUIRE(tr.breakdown_tau);
  CHECK(tr.points.size() < taus.size());
  CHECK(std::abs(tr.points.back().a.a02) > sonine_cumulant_bound);
  CHECK(tr.reason.find("the closure breaks") != std::string::npos);
}

TEST_CASE("elastic collisions: the Maxwellian at equipartition is stationary and energy is conserved weight by weight") {
  // Perfectly rough elastic spheres (eps = 1, beta = 1): detailed balance makes every collisional moment of the
  // Maxwellian at T_rot = T_tr vanish, and energy conservation makes J_v2 / 2 + (q / 8) J_w2 = 0 for every weight
  // (sphere 1's energy change averaged with a weight symmetric in the two spheres) at any alpha.
  for (double q : {0.4, 0.1, 2.0 / 3.0}) {
    const Material m = material(1.0, infinity, 1.0, -1.0, q);
    const SonineMoments eq = sonine_moments(m, 1.0 / q);
    for (int k = 0; k < 5; ++k) {
      CAPTURE(q, k, eq.J[k][0]);
      CHECK(std::abs(eq.J[k][0]) < 1e-12 * (1 + std::abs(eq.J[k][1]) + std::abs(eq.J[k][2])));
    }
    for (double alpha : {0.05, 1.0, 30.0}) {
      const SonineMoments mo = sonine_moments(m, alpha);
      double scale = 0;
      for (int j = 0; j < 4; ++j) scale = std::max({scale, std::abs(mo.J[0][j]), q * std::abs(mo.J[1][j])});
      for (int j = 0; j < 4; ++j) {
        const double v = mo.J[0][j], w = mo.J[1][j];
        CAPTURE(q, alpha, j, v, w, scale);
        CHECK(std::abs(0.5 * v + q / 8.0 * w) <= 1e-12 * scale);
      }
    }
  }
  // Elastic smooth spheres (mu = 0): no exchange with the spins, and the Maxwellian is stationary at any alpha.
  for (double alpha : {0.01, 1.0, 100.0}) {
    const SonineMoments mo = sonine_moments(material(1.0, 0.0, 0.5), alpha);
    for (int k = 0; k < 5; ++k) CHECK(std::abs(mo.J[k][0]) < 1e-12 * (1 + alpha * alpha));
  }
}

TEST_CASE("the quadrature meets its tolerance: a loose tolerance agrees with a tight one to within it") {
  for (const Material& m : {material(0.9, 0.5, 0.5), material(0.87, 0.25, 0.43, -0.2), material(0.6, infinity, 0.1)})
    for (double alpha : {1e-6, 0.5, 1e6}) {
      SonineOptions loose, tight;
      loose.rel_tol = 1e-6;
      tight.rel_tol = 1e-14;
      const SonineMoments a = sonine_moments(m, alpha, loose), b = sonine_moments(m, alpha, tight);
      for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 4; ++j) {
          double scale = 0;
          for (int i = 0; i < 4; ++i) scale = std::max(scale, std::abs(b.J[k][i]));
          CAPTURE(m.mu, alpha, k, j, a.J[k][j], b.J[k][j]);
          CHECK(std::abs(a.J[k][j] - b.J[k][j]) <= 1e-5 * scale);
        }
    }
}

TEST_CASE("the JSON fields and the provenance of a result say what exists and what produced it") {
  // mu = 0: a20 exists, the spin quantities do not (null, with the reason); the fields in their documented order.
  const Material smooth = material(0.9, 0.0, 0.5);
  const SonineStationary st = sonine_stationary(smooth);
  const nlohmann::ordered_json j = sonine_json(st);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  CHECK(keys == std::vector<std::string>{"theta", "a20", "a02", "a11", "reason", "closure_breaks", "closure_reason",
                                         "gaussian_theta", "unstable_theta", "cooling_rate", "growth_rate"});
  CHECK(j["theta"].is_null());
  CHECK(j["a02"].is_null());
  CHECK(j["a20"].get<double>() == *st.a20);
  CHECK(j["reason"].get<std::string>() == st.reason);
  CHECK(j["closure_reason"].is_null());
  const nlohmann::ordered_json p = sonine_provenance(smooth, SonineOptions{}, st).fields();
  CHECK(p["command"] == "sonine");
  CHECK(p["mu"] == 0.0);
  CHECK(p["rel_tol"] == SonineOptions{}.rel_tol);
  CHECK(p["evaluations"] == st.evaluations);
  CHECK(p["seed"].is_null());
  // A trajectory that breaks says so in its provenance, one that holds says "holds".
  const Material near_fold = material(0.9, 0.12, 0.5);
  const std::vector<double> taus{1.0, 1e2, 1e4};
  const SonineTrajectory broken = sonine_trajectory(near_fold, SonineStart{}, taus);
  REQUIRE(broken.breakdown_tau);
  const nlohmann::ordered_json pb = sonine_provenance(near_fold, SonineOptions{}, SonineStart{}, broken).fields();
  CHECK(pb["closure"] == broken.reason);
  CHECK(pb["breakdown_tau"] == *broken.breakdown_tau);
  const SonineTrajectory held = sonine_trajectory(material(0.9, 0.5, 0.5), SonineStart{}, taus);
  CHECK(closure_text(held) == "holds");
  CHECK(sonine_provenance(material(0.9, 0.5, 0.5), SonineOptions{}, SonineStart{}, held).fields()["breakdown_tau"]
            .is_null());
}
