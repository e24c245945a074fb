// The closed-form HCS rates (hcs_rates.hpp) against routes that share none of its algebra: quadrature of the
// Appendix integral in the impact angle (hcs_quadrature.hpp), analytic limits (smooth spheres, constant beta of
// Huthmann & Zippelius 1997), energy conservation, and the printed Eq. (18).
#include "roughcool/theory/hcs_rates.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "rates_test_support.hpp"
#include <cmath>
#include <numbers>
#include <sstream>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_quadrature.hpp"
#include "roughcool/theory/random.hpp"
#include "roughcool/theory/collision.hpp"  // abs_cot_gamma0, Eq. (6)

using namespace roughcool;
using roughcool::test::make;
using roughcool::test::max_abs;

namespace {

std::string describe(const Material& m, double alpha) {
  std::ostringstream s;
  s.precision(17);
  s << "eps=" << m.eps << " mu=" << m.mu << " beta0=" << m.beta0 << " beta_min=" << m.beta_min << " q=" << m.q
    << " alpha=" << alpha;
  return s.str();
}

// Parameter sets over the whole domain, with the extremes drawn on purpose (fixed seed).
struct Sampler {
  RandomStream r{20000901, 2};
  double log_uniform(double lo, double hi) { return std::exp(std::log(lo) + r.uniform() * (std::log(hi) - std::log(lo))); }
  Material material() {
    Material m;
    const double u_eps = r.uniform();
    m.eps = u_eps < 0.15 ? 0.0 : (u_eps < 0.3 ? 1.0 : r.uniform());
    const double u_mu = r.uniform();
    m.mu = u_mu < 0.1 ? infinity : (u_mu < 0.15 ? 0.0 : log_uniform(1e-8, 1e8));
    const double u_b = r.uniform();
    if (u_b < 0.15)
      m.beta0 = -1.0 + log_uniform(1e-15, 1e-2);  // near the smooth end
    else if (u_b < 0.3)
      m.beta0 = 1.0 - (r.uniform() < 0.5 ? 0.0 : log_uniform(1e-15, 1e-2));  // near and at the rough end
    else
      m.beta0 = -1.0 + 2.0 * r.uniform();  // uniform(0,1] never gives exactly -1
    const double u_f = r.uniform();
    if (u_f < 0.35)
      m.beta_min = -1.0;
    else if (u_f < 0.45)
      m.beta_min = m.beta0;
    else if (u_f < 0.55)
      m.beta_min = std::min(m.beta0, -1.0 + log_uniform(1e-12, 1e-2));
    else
      m.beta_min = -1.0 + (m.beta0 + 1.0) * r.uniform();
    const double u_q = r.uniform();
    m.q = u_q < 0.1 ? 2.0 / 3.0 : (u_q < 0.2 ? log_uniform(1e-6, 0.1) : (2.0 / 3.0) * r.uniform());
    validate(m);
    return m;
  }
  double alpha() {
    const double u = r.uniform();
    if (u < 0.1) return 0.0;
    if (u < 0.15) return 1e12;
    return log_uniform(1e-10, 1e12);
  }
};

}  // namespace

TEST_CASE("hcs_rates: closed form = quadrature within 1e-12 on 1500 random parameter sets with the extremes") {
  // Tolerance: 1e-12 relative to the largest of the three terms of each rate (normal, production, friction).
  // Near a zero of a rate (e.g. the asymptotic ratio of Eq. (23)) the terms cancel, and no evaluation of the
  // sum can be accurate relative to the sum itself: relative to the terms is the meaningful measure. Each term
  // is a positive moment, which both routes get to ~1e-16; so we also check every term on its own to 1e-12 of
  // itself, which would catch an error hidden by a small term.
  Sampler s;
  double worst_sum = 0, worst_term = 0;
  std::string worst_where;
  for (int i = 0; i < 1500; ++i) {
    const Material m = s.material();
    const double alpha = s.alpha();
    const auto cf = hcs_reduced_rate_terms(m, alpha);
    const auto cr = hcs_reduced_rates(m, alpha);
    const auto qd = hcs_reduced_rates_quadrature(m, alpha);
    INFO(describe(m, alpha));
    // All terms vanish only for eps = 1 with eta = 0 everywhere (mu = 0 without floor): then demand exact zeros.
    auto rel = [](double a, double b, const RateTerms& t) {
      const double scale = max_abs(t);
      return scale > 0 ? std::abs(a - b) / scale : std::abs(a) + std::abs(b);
    };
    const double dT = rel(cr.trans, qd.reduced.trans, qd.terms.trans);
    const double dR = rel(cr.rot, qd.reduced.rot, qd.terms.rot);
    CHECK(dT <= 1e-12);
    CHECK(dR <= 1e-12);
    auto term_ok = [&](double a, double b) {
      const double d = (a == b) ? 0.0 : std::abs(a - b) / std::max(std::abs(a), std::abs(b));
      worst_term = std::max(worst_term, d);
      return d <= 1e-12;
    };
    CHECK(term_ok(cf.trans.normal, qd.terms.trans.normal));
    CHECK(term_ok(cf.trans.production, qd.terms.trans.production));
    CHECK(term_ok(cf.trans.friction, qd.terms.trans.friction));
    CHECK(term_ok(cf.rot.production, qd.terms.rot.production));
    CHECK(term_ok(cf.rot.friction, qd.terms.rot.friction));
    if (std::max(dT, dR) > worst_sum) {
      worst_sum = std::max(dT, dR);
      worst_where = describe(m, alpha);
    }
  }
  WARN("worst |closed - quadrature| / largest term = " << worst_sum << " at " << worst_where
                                                       << "; worst single term relative = " << worst_term);
}

TEST_CASE("hcs_rates: smooth limit (mu = 0, beta0 -> -1) is Haff's law with no spin-up") {
  // mu = 0: eta = 0 at every impact angle, so the rates are exact: a_T = -(1-eps^2)/4, a_R = 0.
  for (double eps : {0.0, 0.3, 0.97, 1.0})
    for (double alpha : {0.0, 1e-6, 1.0, 1e6, 1e12}) {
      const auto r = hcs_reduced_rates(make(eps, 0.0, 0.8), alpha);
      CHECK(std::abs(r.trans + (1 - eps * eps) / 4) <= 1e-16);
      CHECK(r.rot == 0.0);
    }
  // beta0 -> -1 (excluded from the domain itself): eta0 -> 0, and the rates approach the smooth ones like eta0:
  // |a_T + (1-eps^2)/4| <= eta0 (1 + eta0 (1+alpha)) and |a_R| <= eta0 (alpha + eta0 (1+alpha)/q) since
  // eta <= eta0 pointwise and the eta moments are bounded by the constant-beta ones (Huthmann & Zippelius 1997).
  // The bounds are nearly attained (sticking almost everywhere when eta0 -> 0), so allow rounding: 1e-12
  // relative plus 1e-16 absolute (a few ulp of the 0.1875 that is subtracted).
  for (double d : {1e-3, 1e-9, 1e-15})
    for (double alpha : {0.0, 1.0, 1e6}) {
      const Material m = make(0.5, 0.3, -1.0 + d);
      const double e = eta0(m);
      const auto r = hcs_reduced_rates(m, alpha);
      INFO(describe(m, alpha));
      CHECK(std::abs(r.trans + 0.75 / 4) <= e * (1 + e * (1 + alpha)) * (1 + 1e-12) + 1e-16);
      CHECK(std::abs(r.rot) <= e * (alpha + e * (1 + alpha) / m.q) * (1 + 1e-12) + 1e-16);
      CHECK(e <= d);  // and the bound itself goes to zero with 1 + beta0
    }
}

TEST_CASE("hcs_rates: constant beta (mu = inf) gives the rates of Huthmann & Zippelius 1997") {
  // Huthmann & Zippelius, PRE 56, R6275 (1997), in the units of Eq. (18) (derivation: docs/rates.md):
  //   a_T = -(1-eps^2)/4 + eta0^2 (1+alpha) - eta0,   a_R = eta0^2 (1+alpha)/q - eta0 alpha.
  // 1e-14 of the largest term: the closed form's edge functions reduce to exact 0/1 at mu = inf.
  for (double beta0 : {-0.99, 0.0, 0.5, 1.0})
    for (double eps : {0.0, 0.9, 1.0})
      for (double alpha : {0.0, 0.1, 1.0, 30.0, 1e5, 1e12}) {
        const Material m = make(eps, infinity, beta0);
        const double e = eta0(m);
        const auto r = hcs_reduced_rates(m, alpha);
        const double aT = -(1 - eps * eps) / 4 + e * e * (1 + alpha) - e;
        const double aR = e * e * (1 + alpha) / m.q - e * alpha;
        INFO(describe(m, alpha));
        CHECK(std::abs(r.trans - aT) <= 1e-14 * std::max({(1 - eps * eps) / 4, e * e * (1 + alpha), e}));
        CHECK(std::abs(r.rot - aR) <= 1e-14 * std::max(e * e * (1 + alpha) / m.q, e * alpha));
      }
}

TEST_CASE("hcs_rates: perfectly rough elastic spheres conserve the total energy for every alpha") {
  // Sec. 3.1: beta0 = 1, mu = inf, eps = 1 loses no energy per collision, so d(T + R)/dtau = 0, i.e.
  // a_T + a_R = 0 (the kinetic energy is (3/2)(T + R) per particle). Relative to the largest term: 1e-14.
  for (double q : {0.1, 0.4, 2.0 / 3.0})
    for (double alpha : {0.0, 1e-8, 0.5, 1.0, 1.0 / 0.4, 77.0, 1e8, 1e12}) {
      const Material m = make(1.0, infinity, 1.0, -1.0, q);
      const auto t = hcs_reduced_rate_terms(m, alpha);
      const auto r = hcs_reduced_rates(m, alpha);
      const double scale = std::max(max_abs(t.trans), max_abs(t.rot));
      INFO("q = " << q << ", alpha = " << alpha);
      CHECK(std::abs(r.trans + r.rot) <= 1e-14 * scale);
      // energy is exchanged (the test is not vacuous) unless alpha is the equipartition value 1/q
      if (std::abs(alpha * q - 1.0) > 1e-3) CHECK(std::abs(r.trans) > 1e-3 * scale);
    }
}

TEST_CASE("hcs_rates: the printed Eq. (18) agrees at moderate parameters and fails where predicted") {
  // Printed form (cos(gamma0) in the arctan denominators, as printed in the paper) vs the closed form: at
  // moderate mu both are accurate to rounding, 1e-12 of the largest term allows for the printed form's
  // gamma0 = pi/2 + atan(|cot gamma0|) round trip.
  RandomStream r(1883, 3);
  for (int i = 0; i < 200; ++i) {
    const Material m = make(r.uniform(), 0.05 + 5 * r.uniform(), -0.9 + 1.9 * r.uniform(), -1.0, 0.1 + 0.5 * r.uniform());
    const double alpha = std::exp(-5 + 10 * r.uniform());
    const auto t = hcs_reduced_rate_terms(m, alpha);
    const auto c = hcs_reduced_rates(m, alpha);
    const auto p = detail::printed_eq18(m, alpha);
    INFO(describe(m, alpha));
    CHECK(std::abs(p.trans - c.trans) <= 1e-12 * max_abs(t.trans));
    CHECK(std::abs(p.rot - c.rot) <= 1e-12 * max_abs(t.rot));
  }
  // mu -> inf: cot gamma0 -> 0 and arctan(sqrt(1+alpha) cot gamma0) / (sqrt(1+alpha) cos gamma0) is 0/0. In
  // double, gamma0 = pi/2 + atan(0) gives cos(gamma0) = 6e-17, not 0, so at mu = inf the printed form returns
  // 0 for that quotient instead of its limit 1/sin(gamma0) = 1: a_T comes out wrong by eta_c/2 (no NaN to warn).
  // At large finite mu the quotient keeps a relative error ~6e-17/|cos gamma0|.
  const Material rough = make(0.9, infinity, 0.5);
  const auto at_inf = detail::printed_eq18(rough, 1.0);
  CHECK(std::abs(at_inf.trans - hcs_reduced_rates(rough, 1.0).trans) == Approx(eta0(rough) / 2).epsilon(1e-12));
  const Material large = make(0.9, 1e8, 0.5);
  const double err_large = std::abs(detail::printed_eq18(large, 1.0).trans - hcs_reduced_rates(large, 1.0).trans) /
                           max_abs(hcs_reduced_rate_terms(large, 1.0).trans);
  WARN("mu = 1e8: printed Eq. (18) error relative to the largest term of a_T: " << err_large);
  CHECK(err_large > 1e-12);  // documents the loss
  // mu -> 0: gamma0 = pi - delta formed in double carries an absolute error ~1e-16, i.e. a relative error
  // ~1e-16/delta in sin(gamma0) = eta_c/eta0. At eps = 1 the friction terms are the whole rate, so the printed
  // form's error relative to the terms grows like 1/delta; the closed form stays at rounding (checked against
  // quadrature, which has no such round trip).
  const Material small = make(1.0, 1e-9, 0.5);
  const auto t = hcs_reduced_rate_terms(small, 0.5);
  const auto q = hcs_reduced_rates_quadrature(small, 0.5);
  const auto p = detail::printed_eq18(small, 0.5);
  const double err_printed = std::abs(p.rot - q.reduced.rot) / max_abs(t.rot);
  const double err_closed = std::abs(hcs_reduced_rates(small, 0.5).rot - q.reduced.rot) / max_abs(t.rot);
  WARN("mu = 1e-9, eps = 1: printed Eq. (18) error " << err_printed << ", closed form error " << err_closed
                                                     << " (relative to the largest term of a_R)");
  CHECK(err_closed <= 1e-14);
  CHECK(err_printed > 1e-12);  // documents the loss; if this fails, the printed form got more accurate
}

TEST_CASE("hcs_rates: T down to 1e-200 and R = 0 through hcs_rates()") {
  // Degree-3/2 homogeneity: hcs_rates(T, R) must equal the reduced rates at alpha = R/(qT) with the prefactors
  // T^{1/2} (log form) and T^{3/2}; the log form stays finite where T^{3/2} underflows.
  const Material m = make(0.9, 0.5, 0.5);
  for (double T : {1.0, 1e-10, 1e-100, 1e-200}) {
    const auto r0 = hcs_rates(m, T, 0.0);
    const auto red0 = hcs_reduced_rates(m, 0.0);
    INFO("T = " << T);
    CHECK(std::isfinite(r0.dlnT_dtau));
    CHECK(r0.dlnT_dtau == Approx(std::sqrt(T) * red0.trans).epsilon(1e-15));
    CHECK(r0.reduced.rot == red0.rot);
    CHECK(r0.reduced.rot > 0.0);               // R = 0 is spun up ...
    CHECK(r0.dlnR_dtau == infinity);           // ... from zero: d ln R / dtau = +inf is the honest answer
    CHECK(r0.dR_dtau >= 0.0);
    // A finite ratio R/T = 0.4 (alpha = 1) at the same small T.
    const auto r1 = hcs_rates(m, T, 0.4 * T);
    const auto red1 = hcs_reduced_rates(m, 1.0);
    CHECK(r1.dlnT_dtau == Approx(std::sqrt(T) * red1.trans).epsilon(1e-15));
    CHECK(r1.dlnR_dtau == Approx(std::sqrt(T) * red1.rot / 0.4).epsilon(1e-14));
    CHECK(std::isfinite(r1.dlnR_dtau));
  }
  CHECK(hcs_rates(m, 1.0, 0.0).dT_dtau == Approx(hcs_reduced_rates(m, 0.0).trans).epsilon(1e-15));
  CHECK_THROWS_AS(hcs_rates(m, 0.0, 1.0), InvalidParameter);
  // Below 1e-200, T^{3/2} underflows: the rates would be 0 (Monte Carlo: 0 +- 0); the reduced rates hold there.
  CHECK_THROWS_WITH(hcs_rates(m, 1e-300, 0.0), Catch::Contains("T = 1e-300 is out of range: allowed [1e-200, 1e200]"));
  CHECK_THROWS_AS(hcs_rates(m, 1.0, -1e-300), InvalidParameter);
  CHECK_THROWS_AS(hcs_rates(m, std::nan(""), 1.0), InvalidParameter);
}

TEST_CASE("hcs_rates: mu = 1e-200 keeps the spin loss of Eq. (21) (regression: cot^2(gamma0) overflowed to mu = 0)") {
  // For mu -> 0 (gamma0 = pi - delta, delta ~ 1/|cot gamma0|), Eq. (21): a_R = -K q alpha / sqrt(1 + alpha),
  // K = pi delta (1 + beta0) / (8 (1 + q)); the next order is O(delta) relative, i.e. nothing at delta ~ 1e-200.
  for (double mu : {1e-100, 1e-200, 1e-300}) {
    const Material m = make(0.9, mu, 0.5);
    const double delta = std::atan2(1.0, abs_cot_gamma0(m));
    const double K = std::numbers::pi * delta * (1 + m.beta0) / (8 * (1 + m.q));
    for (double alpha : {0.1, 1.0, 1e6}) {
      INFO("mu = " << mu << ", alpha = " << alpha);
      const auto r = hcs_reduced_rates(m, alpha);
      CHECK(r.rot == Approx(-K * m.q * alpha / std::sqrt(1 + alpha)).epsilon(1e-12));
      CHECK(r.trans == Approx(-(1 - 0.81) / 4).epsilon(1e-12));
    }
  }
}

TEST_CASE("hcs_rates: T and R above 1e200 are refused by name (regression: T = 1e300 wrote -inf)") {
  const Material m = make(0.9, 0.5, 0.5);
  CHECK(std::isfinite(hcs_rates(m, 1e200, 1e200).dT_dtau));
  CHECK_THROWS_WITH(hcs_rates(m, 1e300, 0.0), Catch::Contains("T = 1e+300 is out of range: allowed [1e-200, 1e200]"));
  CHECK_THROWS_WITH(hcs_rates(m, 1.0, 1e300), Catch::Contains("R = 1e+300 is out of range: allowed [0, 1e200]"));
}
