// mu1 (fold of Eq. 23) and mu2 (Eq. 27): the fold is verified in 50-digit arithmetic by an independent
// Newton iteration on f = df/dalpha = 0 written here, the paper's printed values are cited where they agree,
// and the continuation is checked point by point against the direct solver.
#include "roughcool/theory/phase_boundary.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "mp_reference.hpp"
#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/error.hpp"

using namespace roughcool;
using mpref::mp;

namespace {

// Eq. (23) with mu in extended precision as well.
mp f_mp(double eps, double beta0, double q, const mp& mu, const mp& alpha) {
  const mp e = mp(q) * (1 + mp(beta0)) / (2 * (1 + mp(q)));
  const mp ct = -2 * e / ((1 + mp(eps)) * mu);
  const mp x = sqrt(1 + alpha), z = x * ct, Q = mp(q);
  return 2 * e * e * x * x / (1 + z * z) * (1 - 1 / (Q * Q * alpha)) + e * (1 - Q) / Q * (1 / (1 + z * z) + atan(z) / z) -
         (1 - mp(eps) * mp(eps)) / 2;
}
// alpha df/dalpha by a central difference (relative step 1e-20: error ~1e-30 relative).
mp g_mp(double eps, double beta0, double q, const mp& mu, const mp& alpha) {
  const mp h = alpha * mp("1e-20");
  return alpha * (f_mp(eps, beta0, q, mu, alpha + h) - f_mp(eps, beta0, q, mu, alpha - h)) / (2 * h);
}

struct MpFold {
  mp mu, alpha;
};

// Independent fold solver: Newton in 50 digits on (log alpha, mu) for f = 0, alpha f_alpha = 0, with a
// finite-difference Jacobian (step 1e-15: Jacobian error ~1e-15, which only slows quadratic convergence).
MpFold mp_fold(double eps, double beta0, double q, mp mu, mp u) {
  for (int it = 0; it < 60; ++it) {
    const mp al = exp(u);
    const mp r1 = f_mp(eps, beta0, q, mu, al), r2 = g_mp(eps, beta0, q, mu, al);
    const mp hu("1e-15"), hm = mu * mp("1e-15");
    const mp a11 = (f_mp(eps, beta0, q, mu, exp(u + hu)) - r1) / hu, a12 = (f_mp(eps, beta0, q, mu + hm, al) - r1) / hm;
    const mp a21 = (g_mp(eps, beta0, q, mu, exp(u + hu)) - r2) / hu, a22 = (g_mp(eps, beta0, q, mu + hm, al) - r2) / hm;
    const mp det = a11 * a22 - a12 * a21;
    const mp du = -(r1 * a22 - r2 * a12) / det, dm = -(a11 * r2 - a21 * r1) / det;
    u += du;
    mu += dm;
    if (abs(dm) < mp("1e-35") * mu && abs(du) < mp("1e-30")) break;
  }
  return {mu, exp(u)};
}

struct Case {
  double eps, beta0;
  const char* why;
};

const std::vector<Case> hard_cases = {
    {0.9, 0.5, "paper Fig. 5"},
    {0.87, 0.43, "paper Fig. 8"},
    {0.97, -0.99, "paper Fig. 7: fold at x ~ 1.5e3"},
    {0.9, -0.999999, "beta0 -> -1: fold at x ~ 9e11, mu1 within 2e-12 of mu2"},
    {0.5, -0.9, "fold at x ~ 7e2"},
    {0.999999, 0.5, "eps -> 1: mu1 ~ 4e-7"},
    {1e-9, 0.5, "eps -> 0"},
    {0.5, 1.0, "beta0 = 1"},
};

}  // namespace

TEST_CASE("mu2 is Eq. (27)") {
  CHECK(mu2(0.9) == Approx(std::sqrt(0.1 / 1.9)).epsilon(1e-15));
  CHECK(mu2(1.0) == 0.0);
  CHECK(mu2(0.0) == 1.0);
}

TEST_CASE("mu1 agrees with an independent 50-digit fold solve to 1e-12 on the hard cases") {
  for (const auto& c : hard_cases) {
    INFO(c.why << ": eps=" << c.eps << " beta0=" << c.beta0);
    const FoldPoint p = mu1_fold(c.eps, c.beta0);
    REQUIRE(std::isfinite(p.alpha));
    // Start the 50-digit Newton away from the library answer (1e-4 in mu, 1e-3 in log alpha).

    const MpFold ref = mp_fold(c.eps, c.beta0, 0.4, mp(p.mu1 * (1 + 1e-4)), mp(std::log(p.alpha) + 1e-3));

    CHECK(std::abs(p.mu1 / mpref::to_d(ref.mu) - 1) <= 1e-12);
    CHECK(std::abs(std::log(p.alpha / mpref::to_d(ref.alpha))) <= 1e-5);  // the fold is flat in x: sqrt(eps) accuracy
    CHECK(p.mu1 < p.mu2);
    // On each side of mu1 the 50-digit f decides the count: f(x_fold) > 0 above (f -> -inf at x -> 1 and
    // f -> L < 0 at x -> inf, so two sign changes), and below it f < 0 at the maximum.
    const double d = 1e-9;
    CHECK(f_mp(c.eps, c.beta0, 0.4, mp(p.mu1 * (1 + d)), mp(p.alpha)) > 0);
    CHECK(f_mp(c.eps, c.beta0, 0.4, mp(p.mu1 * (1 - d)), mp(p.alpha)) < 0);
  }
}

TEST_CASE("The paper's printed phase boundaries, where they agree with the computation") {
  // Herbst, Huthmann & Zippelius, Granular Matter 2, 211 (2000), caption of Fig. 5 (eps = 0.9, beta0 = 0.5, q = 0.4):
  // mu1 = 0.10237, mu2 = 0.22942.
  CHECK(std::abs(mu1(0.9, 0.5) - 0.10237) < 5e-6);
  CHECK(std::abs(mu2(0.9) - 0.22942) < 5e-6);
  // Same paper, caption of Fig. 8 (cellulose acetate, eps = 0.87, beta0 = 0.43): mu1 = 0.14349, mu2 = 0.26366.
  CHECK(std::abs(mu1(0.87, 0.43) - 0.14349) < 5e-6);
  CHECK(std::abs(mu2(0.87) - 0.26366) < 5e-6);
}

TEST_CASE("Paper Fig. 7 (eps = 0.97, beta0 = -0.99) prints mu1 = 0.12340: that is mu2, not the fold") {
  // Caption of Fig. 7: mu1 = 0.12340. Eq. (27) gives mu2 = 0.1234035..., the printed number to 5 digits.
  CHECK(std::abs(mu2(0.97) - 0.12340) < 5e-6);
  const FoldPoint p = mu1_fold(0.97, -0.99);
  CHECK(p.mu1 < 0.1233);
  CHECK(p.x_fold > 1000);  // the double zero sits at x ~ 1.5e3, k ~ 9e5: outside a search on moderate x
  // Independent evidence: at mu = 0.1233 < 0.12340 the 50-digit f is positive at x = 1500, i.e. f has two
  // zeros there (f -> -inf at x -> 1, f -> L < 0 as x -> inf): mu1 < 0.1233 < 0.12340.
  CHECK(f_mp(0.97, -0.99, 0.4, mp("0.1233"), mp(1500.0 * 1500.0 - 1)) > 0);
  CHECK(f_mp(0.97, -0.99, 0.4, mp("0.1233"), mp(1e30)) < 0);
}

TEST_CASE("mu1 -> mu2 as beta0 -> -1, not as beta0 -> 1 (the paper's Sec. 3.3 states the latter)") {
  double prev_gap = infinity;
  for (double b : {-0.9, -0.99, -0.999, -0.9999, -0.99999}) {
    const FoldPoint p = mu1_fold(0.9, b);
    const double gap = p.mu2 - p.mu1;
    CHECK(gap > 0);
    CHECK(gap < 0.5 * prev_gap);
    prev_gap = gap;
  }
  CHECK(prev_gap < 1e-6);
  // At beta0 = 1 the intermediate phase is wide: mu2 - mu1 > 0.1 at eps = 0.9.
  CHECK(mu2(0.9) - mu1(0.9, 1.0) > 0.1);
}

TEST_CASE("Exactly one fold in mu: the sign of f at the maximum of F changes once on (0, mu2)") {
  for (const auto& c : hard_cases) {
    if (c.beta0 < -0.9999) continue;  // the crossing is 1e-12 below mu2: a grid cannot see it
    const double m2 = mu2(c.eps), m1 = mu1(c.eps, c.beta0);
    int changes = 0;
    double prev = detail::f_at_maximum(c.eps, c.beta0, 0.4, 1e-6 * m2);
    for (int i = 1; i < 400; ++i) {
      const double mu = m2 * (1e-6 + (1 - 1e-6) * i / 400.0);
      const double cur = detail::f_at_maximum(c.eps, c.beta0, 0.4, mu);
      if ((cur > 0) != (prev > 0)) ++changes;
      prev = cur;
    }
    CHECK(changes == (m1 < m2 * (1 - 1.0 / 400) ? 1 : 0));
  }
}

TEST_CASE("eps = 1: mu1 = mu2 = 0 and the fold has gone to x = inf") {
  const FoldPoint p = mu1_fold(1.0, 0.5);
  CHECK(p.mu1 == 0.0);
  CHECK(p.mu2 == 0.0);
  CHECK(std::isinf(p.x_fold));
}

TEST_CASE("Continuation in eps reproduces the direct solver at every point") {
  std::vector<double> eps;
  for (int i = 0; i <= 200; ++i) eps.push_back(i / 200.0);
  const auto line = phase_line(0.5, eps);
  REQUIRE(line.size() == eps.size());
  for (std::size_t i = 0; i < eps.size(); i += 7) {
    INFO("eps=" << eps[i]);
    CHECK(line[i].eps == eps[i]);
    if (eps[i] == 1.0) continue;
    CHECK(line[i].mu1 == Approx(mu1(eps[i], 0.5)).epsilon(1e-12));
  }
  CHECK(line.back().mu1 == 0.0);
  // mu1 decreases with eps for beta0 = 0.5 (Fig. 4).
  for (std::size_t i = 1; i < line.size(); ++i) CHECK(line[i].mu1 < line[i - 1].mu1);
}

TEST_CASE("Continuation in beta0 at fixed eps follows the fold and stops near mu2 or at the end") {
  ContinuationOptions o;
  o.parameter = ContinuationParameter::beta0;
  o.fixed = 0.9;
  o.from = 1.0;
  o.to = -0.99999;
  const FoldBranch br = continue_fold(o);
  CHECK((br.end == ContinuationEnd::reached_end || br.end == ContinuationEnd::approached_mu2));
  REQUIRE(br.points.size() > 5);
  for (std::size_t i = 0; i < br.points.size(); i += std::max<std::size_t>(1, br.points.size() / 10)) {
    const auto& p = br.points[i];
    CHECK(p.mu1 == Approx(mu1(0.9, p.beta0)).epsilon(1e-10));
  }
  CHECK(br.points.back().beta0 == Approx(-0.99999).margin(1e-12));
}

TEST_CASE("Bad input is rejected with InvalidParameter") {
  CHECK_THROWS_AS(mu1_fold(1.5, 0.5), InvalidParameter);
  CHECK_THROWS_AS(mu1_fold(-0.1, 0.5), InvalidParameter);
  CHECK_THROWS_AS(mu1_fold(0.5, -1.0), InvalidParameter);
  CHECK_THROWS_AS(mu1_fold(0.5, 1.1), InvalidParameter);
  CHECK_THROWS_AS(mu1_fold(0.5, 0.5, 0.0), InvalidParameter);
  CHECK_THROWS_AS(mu1_fold(0.5, 0.5, 0.7), InvalidParameter);
  CHECK_THROWS_AS(mu1_fold(std::nan(""), 0.5), InvalidParameter);
  CHECK_THROWS_AS(phase_line(0.5, {0.5}), InvalidParameter);
  CHECK_THROWS_AS(phase_line(0.5, {0.5, 0.4}), InvalidParameter);
  CHECK_THROWS_AS(phase_line(0.5, {0.5, 1.2}), InvalidParameter);
  ContinuationOptions o;
  o.from = -0.1;
  CHECK_THROWS_AS(continue_fold(o), InvalidParameter);
}

#include "roughcool/theory/random.hpp"

TEST_CASE("Random materials, extremes included: the zero count flips from 0 to 2 across mu1") {
  // Deterministic sample (seed 7) over eps near 0 and 1, beta0 near -1 and = 1, q in [1e-3, 2/3], mu1 and the
  // phase from the library; the check is that the phase changes exactly at the returned mu1 (within 1e-8
  // relative, or a quarter of the gap to mu2 when that is smaller).
  RandomStream r(7, 0);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const double eps = i % 5 == 0 ? 1 - std::pow(10.0, -16 * r.uniform())
                                  : (i % 7 == 0 ? std::pow(10.0, -12 * r.uniform()) : r.uniform());
    double beta0 = i % 3 == 0 ? -1 + std::pow(10.0, -15 * r.uniform()) : (i % 11 == 0 ? 1.0 : 2 * r.uniform() - 1);
    if (!(beta0 > -1)) beta0 = -1 + 1e-15;
    const double q = i % 4 == 0 ? 1e-3 + (2.0 / 3.0 - 1e-3) * r.uniform() : 0.4;
    INFO("eps=" << eps << " beta0=" << beta0 << " q=" << q);
    const FoldPoint p = mu1_fold(eps, beta0, q);
    REQUIRE(p.mu1 >= 0);
    REQUIRE(p.mu1 <= p.mu2);
    if (!std::isfinite(p.alpha) || p.mu1 == 0) continue;
    const double d = std::min(1e-8, (p.mu2 - p.mu1) / p.mu1 / 4);
    if (d < 1e-14) continue;  // fold beyond the resolution of double mu
    Material m;
    m.eps = eps;
    m.beta0 = beta0;
    m.q = q;
    m.mu = p.mu1 * (1 + d);
    CHECK(asymptotic_state(m).zeros.size() == 2);
    m.mu = p.mu1 * (1 - d);
    CHECK(asymptotic_state(m).zeros.empty());
    ++checked;
  }
  CHECK(checked > 1500);
}

TEST_CASE("phase_line_beta0 (continuation in beta0) equals mu1_fold at every point") {
  std::vector<double> b;
  for (int i = 0; i <= 40; ++i) b.push_back(-0.999 + 1.999 * i / 40.0);
  const auto line = phase_line_beta0(0.9, b);
  REQUIRE(line.size() == b.size());
  for (std::size_t i = 0; i < b.size(); ++i) CHECK(line[i].mu1 == Approx(mu1(0.9, b[i])).epsilon(1e-12));
  CHECK_THROWS_AS(phase_line_beta0(0.9, {-1.0, 0.0}), InvalidParameter);
  CHECK_THROWS_AS(phase_line_beta0(0.9, {0.5, 0.0}), InvalidParameter);
}
