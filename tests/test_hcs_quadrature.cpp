// The quadrature route to the HCS rates (hcs_quadrature.hpp), checked against results that need no quadrature:
// the normalisation integral, the constant-beta rates of Huthmann & Zippelius (1997), the beta_min = beta0
// case (Fig. 10 caption), the paper's small-mu expansion Eqs. (20)-(21), and the collision rule's own beta(gamma).
#include "roughcool/theory/hcs_quadrature.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "rates_test_support.hpp"
#include <cmath>
#include <numbers>

#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/error.hpp"

using namespace roughcool;
using roughcool::test::make;
using roughcool::test::max_abs;

namespace {

const double alphas[] = {0.0, 1e-9, 1e-3, 0.25, 1.0, 7.5, 1e3, 1e6, 1e9, 1e12};

}  // namespace

TEST_CASE("hcs_quadrature: the normal weight integrates to 1/2, so smooth spheres follow Haff's law") {
  // N = (1+alpha)^2 int_0^1 x/(1+alpha x)^3 dx = 1/2 exactly; the quadrature reaches it to a few ulp for every
  // alpha (1e-15: ~5 ulp of 1/2 summed over up to 15 pieces). mu = 0 is the smooth limit: a_T = -(1-eps^2)/4.
  for (double alpha : alphas) {
    const auto r = hcs_reduced_rates_quadrature(make(0.7, 0.0, 0.5), alpha);
    INFO("alpha = " << alpha);
    CHECK(std::abs(r.N - 0.5) <= 1e-15);
    CHECK(std::abs(r.reduced.trans - (-(1.0 - 0.49) / 4.0)) <= 1e-15);
    CHECK(r.reduced.rot == 0.0);  // eta = 0 for every impact angle: no tangential impulse at all
  }
}

TEST_CASE("hcs_quadrature: constant beta (mu = inf) gives the rates of Huthmann & Zippelius 1997") {
  // Huthmann & Zippelius, PRE 56, R6275 (1997), constant tangential restitution, in the units of Eq. (18):
  //   a_T = -(1-eps^2)/4 + eta0^2 (1+alpha) - eta0,   a_R = eta0^2 (1+alpha)/q - eta0 alpha.
  // (With eta constant the Appendix integral is elementary: int_0^1 (1-x)/(1+alpha x)^3 dx = 1/(2(1+alpha)).)
  // Tolerance 1e-14 of the largest term: a few ulp per term; no cancellation in the terms themselves.
  for (double beta0 : {-0.999, -0.3, 0.5, 1.0})
    for (double q : {0.05, 0.4, 2.0 / 3.0})
      for (double alpha : alphas) {
        const Material m = make(0.8, infinity, beta0, -1.0, q);
        const double e = eta0(m);
        const double aT = -(1 - 0.64) / 4 + e * e * (1 + alpha) - e;
        const double aR = e * e * (1 + alpha) / q - e * alpha;
        const auto r = hcs_reduced_rates_quadrature(m, alpha);
        const double scaleT = std::max({0.09, e * e * (1 + alpha), e});
        const double scaleR = std::max(e * e * (1 + alpha) / q, e * alpha);
        INFO("beta0 = " << beta0 << ", q = " << q << ", alpha = " << alpha);
        CHECK(std::abs(r.reduced.trans - aT) <= 1e-14 * scaleT);
        CHECK(std::abs(r.reduced.rot - aR) <= 1e-14 * scaleR);
      }
}

TEST_CASE("hcs_quadrature: beta_min = beta0 removes every mu dependence (Fig. 10 caption)") {
  // With the floor at beta0 the rule is constant beta0 for any mu, so the rates equal the mu = inf ones.
  // 1e-14: both sides are quadratures with ~1e-16 error; different breakpoints, so not bit-identical.
  for (double mu : {1e-8, 0.02, 0.3, 5.0, 1e8})
    for (double alpha : {0.0, 0.5, 40.0, 1e10}) {
      const auto r = hcs_reduced_rates_quadrature(make(0.6, mu, 0.3, 0.3), alpha);
      const auto c = hcs_reduced_rates_quadrature(make(0.6, infinity, 0.3, 0.3), alpha);
      INFO("mu = " << mu << ", alpha = " << alpha);
      CHECK(r.M1 == Approx(c.M1).epsilon(1e-14));
      CHECK(r.M2 == Approx(c.M2).epsilon(1e-14));
    }
}

TEST_CASE("hcs_quadrature: small mu reproduces the paper's expansion, Eqs. (20) and (21)") {
  // gamma0 = pi - delta with delta -> 0: a_T -> -(1-eps^2)/4 (Eq. 20) and, at T = 1, R = q alpha,
  //   a_R = -pi delta (1+beta0) / (8 (1+q)) * q alpha / sqrt(1+alpha)        (Eq. 21).
  // The neglected terms are one order higher in delta, so the relative deviation must shrink like delta:
  // we require it to be below 3 delta and to drop by ~100x when mu (hence delta) drops by 100x.
  const double alpha = 2.0;
  double prev_dev = 0;
  for (double mu : {1e-3, 1e-5, 1e-7}) {
    const Material m = make(0.5, mu, 0.5);
    const double delta = std::atan(1.0 / abs_cot_gamma0(m));
    const auto r = hcs_reduced_rates_quadrature(m, alpha);
    const double eq21 = -std::numbers::pi * delta * (1 + m.beta0) / (8 * (1 + m.q)) * m.q * alpha / std::sqrt(1 + alpha);
    const double dev = std::abs(r.reduced.rot / eq21 - 1.0);
    INFO("mu = " << mu << ", delta = " << delta << ", relative deviation from Eq. (21) = " << dev);
    CHECK(dev <= 3.0 * delta);
    CHECK(std::abs(r.reduced.trans + (1 - 0.25) / 4) <= 3.0 * delta);
    if (prev_dev > 0) CHECK(dev < prev_dev / 30);
    prev_dev = dev;
  }
}

TEST_CASE("hcs_quadrature: the eta it integrates is the collision rule's beta(gamma)") {
  // The quadrature calls CollisionRule::eta(|cos gamma|, sin gamma); beta_at_angle(gamma) is the same rule.
  // Compare through eta_of_beta at impact angles away from pi/2 (where 1 + beta rounds): 1e-15 absolute in eta.
  const CollisionRule rule(make(0.4, 0.35, 0.6, -0.2));
  for (int i = 1; i < 200; ++i) {
    const double gamma = std::numbers::pi / 2 + i * (std::numbers::pi / 2) / 200;
    const double via_beta = eta_of_beta(rule.beta_at_angle(gamma), 0.4);
    CHECK(std::abs(via_beta - rule.eta(-std::cos(gamma), std::sin(gamma))) <= 1e-15);
  }
}

TEST_CASE("hcs_quadrature: breakpoints at gamma0, at the floor and on the 1/sqrt(alpha) scale") {
  // Without the floor: 2 halves; + gamma0; + the floor angle; + the peak scale for large alpha.
  CHECK(hcs_reduced_rates_quadrature(make(0.9, infinity, 0.5), 1.0).intervals == 2);
  CHECK(hcs_reduced_rates_quadrature(make(0.9, 0.5, 0.5), 1.0).intervals == 3);
  CHECK(hcs_reduced_rates_quadrature(make(0.9, 0.5, 0.5, 0.0), 1.0).intervals == 4);
  CHECK(hcs_reduced_rates_quadrature(make(0.9, 0.5, 0.5, 0.0), 1e12).intervals > 10);
  // The GSL error estimate stays at its floor (50 DBL_EPSILON) even at alpha = 1e12.
  CHECK(hcs_reduced_rates_quadrature(make(0.9, 0.5, 0.5, 0.0), 1e12).rel_error <= 1.2e-14);
}

TEST_CASE("hcs_quadrature: bad alpha and bad materials are rejected") {
  CHECK_THROWS_AS(hcs_reduced_rates_quadrature(make(0.9, 0.5, 0.5), -1.0), InvalidParameter);
  CHECK_THROWS_AS(hcs_reduced_rates_quadrature(make(0.9, 0.5, 0.5), std::nan("")), InvalidParameter);
  CHECK_THROWS_AS(hcs_reduced_rates_quadrature(make(0.9, 0.5, 0.5), infinity), InvalidParameter);
  CHECK_THROWS_AS(hcs_reduced_rates_quadrature(make(1.5, 0.5, 0.5), 1.0), InvalidParameter);
  CHECK_THROWS_AS(hcs_reduced_rates_quadrature(make(0.9, 0.5, 0.5, 0.7), 1.0), InvalidParameter);
}

TEST_CASE("hcs_quadrature: alpha up to 2.5e300 (regression: the weight overflowed and GSL failed at R/T = 1e300)") {
  // mu = inf against Huthmann & Zippelius 1997 (see above); finite mu against the closed form, relative to the
  // largest term. W itself would peak at ~alpha^{3/2}; the moments are O(alpha) at most.
  for (double alpha : {1e200, 1e250, 2.5e300}) {
    INFO("alpha = " << alpha);
    const Material rough = make(0.8, infinity, 0.5, -1.0, 0.4);
    const double e = eta0(rough);
    const auto r = hcs_reduced_rates_quadrature(rough, alpha);
    CHECK(r.reduced.trans == Approx(-(1 - 0.64) / 4 + e * e * (1 + alpha) - e).epsilon(1e-13));
    CHECK(r.reduced.rot == Approx(e * e * (1 + alpha) / 0.4 - e * alpha).epsilon(1e-13));
    const Material m = make(0.9, 0.5, 0.5, -1.0, 0.4);
    const auto qd = hcs_reduced_rates_quadrature(m, alpha);
    const auto cf = hcs_reduced_rates(m, alpha);
    CHECK(std::isfinite(qd.reduced.rot));
    CHECK(qd.reduced.trans == Approx(cf.trans).epsilon(1e-12));
    CHECK(qd.reduced.rot == Approx(cf.rot).epsilon(1e-12));
  }
}
