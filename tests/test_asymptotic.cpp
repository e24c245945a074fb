// Eq. (23): accuracy of f and df/dx against an independent 50-digit evaluation, the limits Eqs. (24)-(26),
// the monotonicity facts behind the zero count, zeros by sign change, stability from the flow of k, and the
// consistency of f with the rates of Eq. (18) in their integral form (a separate quadrature route).
#include "roughcool/theory/asymptotic.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/numeric/odeint.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "mp_reference.hpp"
#include "roughcool/theory/error.hpp"
#include "fixtures.hpp"
#include "roughcool/theory/phase_boundary.hpp"  // mu2, Eq. (27)
#include "roughcool/theory/collision.hpp"  // abs_cot_gamma0, Eq. (6)

using namespace roughcool;

namespace {

Material mat(double eps, double mu, double beta0, double q = 0.4) { return test::make(eps, mu, beta0, -1.0, q); }

mpref::Params P(const Material& m) { return {m.eps, m.mu, m.beta0, m.q}; }

// Sum of the magnitudes of the terms the library adds for f at alpha: its rounding error is a few ulps of this.
double term_scale(const Material& m, double alpha) {
  const double e = eta0(m), c = abs_cot_gamma0(m), q = m.q, X2 = 1 + alpha, E = 0.5 * (1 - m.eps * m.eps);
  const double w = 1 + c * c * X2, h = X2 / w, y = c * std::sqrt(X2);
  const double A = 1 / w + (y == 0 ? 1.0 : std::atan(y) / y);
  const double common = 2 * e * e * h / (q * q * alpha) + e * (1 - q) / q * A;
  if (c * c * X2 <= 1.0) return 2 * e * e * h + common + E;
  const double L = 0.5 * (1 + m.eps) * (1 + m.eps) * m.mu * m.mu - E;
  return std::abs(L) + 2 * e * e / (c * c * w) + common;
}

const std::vector<Material> materials = {
    mat(0.9, 0.5, 0.5),       mat(0.9, 0.15, 0.5),         mat(0.9, infinity, 0.5),  mat(0.3, 0.2, 0.5),
    mat(0.9, 1e-8, 0.5),      mat(0.97, 0.1232, -0.99),    mat(0.0, 0.93, 1.0),      mat(0.999, 1e-3, 0.9),
    mat(0.9, 1e6, 0.2, 0.1),  mat(0.9, mu2(0.9), 0.5),     mat(0.5, 0.3, -0.999999), mat(1.0, 0.05, 0.5, 2.0 / 3.0),
};

std::vector<double> alpha_grid() {
  // x from 1 + 1e-12 (alpha = 2e-12) to 1e12 (alpha = 1e24), geometric.
  std::vector<double> a;
  for (double l = std::log(2e-12); l <= std::log(1e24); l += 0.37) a.push_back(std::exp(l));
  return a;
}

}  // namespace

TEST_CASE("f and df/dalpha agree with a 50-digit evaluation of Eq. (23) from x = 1+1e-12 to 1e12") {
  for (const auto& m : materials) {
    const AsymptoticFunction F(m);
    for (double a : alpha_grid()) {
      const mpref::mp ref = mpref::f_alpha(P(m), mpref::mp(a));
      // Each of the <= 5 terms carries a few ulps (<= 1e-15 relative); 1e-14 of their magnitude bounds the sum.
      INFO("eps=" << m.eps << " mu=" << m.mu << " beta0=" << m.beta0 << " alpha=" << a);
      CHECK(std::abs(F.f_alpha(a) - mpref::to_d(ref)) <= 1e-14 * term_scale(m, a));
      if (m.mu == infinity || a > 1e20) continue;  // derivative reference below needs alpha(1 +- 1e-20) distinct
      const double dref = mpref::to_d(mpref::df_dalpha(P(m), mpref::mp(a)));
      // Analytic derivative: all terms but one are positive; the arctan term is relatively accurate (series
      // below y = 1/2). 1e-13 relative to |df| + the positive part leaves room for ~10 ulps of cancellation.
      const double d = F.df_dalpha(a);
      CHECK(std::abs(d - dref) <= 1e-12 * (std::abs(dref) + std::abs(d)) + 1e-300);
    }
  }
}

TEST_CASE("df/dx = 2 x df/dalpha against a central difference in x (extended precision)") {
  const Material m = mat(0.9, 0.15, 0.5);
  const AsymptoticFunction F(m);
  for (double x : {1.0 + 1e-9, 1.3, 2.0, 5.0, 40.0, 1e4}) {
    const mpref::mp X(x), h = X * mpref::mp("1e-22");
    const double ref = mpref::to_d((mpref::f(P(m), X + h) - mpref::f(P(m), X - h)) / (2 * h));
    CHECK(F.df_dx(x) == Approx(ref).epsilon(1e-12));
  }
}

TEST_CASE("Eq. (24): mu = inf gives k = X + sqrt(X^2 + 1), a zero of the printed Eq. (23)") {
  for (double eps : {0.0, 0.3, 0.9, 1.0})
    for (double beta0 : {-0.9, 0.0, 0.5, 1.0}) {
      const Material m = mat(eps, infinity, beta0);
      const AsymptoticState st = asymptotic_state(m);
      REQUIRE(st.zeros.size() == 1);
      CHECK(st.phase == Phase::rough);
      // Independent: the 50-digit Eq. (23) changes sign across k(1 -+ 1e-12).
      const double a = st.zeros[0].alpha;
      CHECK(mpref::f_alpha(P(m), mpref::mp(a * (1 - 1e-12))) < 0);
      CHECK(mpref::f_alpha(P(m), mpref::mp(a * (1 + 1e-12))) > 0);
      // The finite-mu machinery converges to it: mu = 1e8 is within ~1/mu^2 of the limit.
      const AsymptoticState big = asymptotic_state(mat(eps, 1e8, beta0));
      REQUIRE(big.zeros.size() == 1);
      CHECK(big.zeros[0].k == Approx(st.zeros[0].k).epsilon(1e-9));
    }
}

TEST_CASE("Eq. (25): f -> -inf as x -> 1, with alpha f -> -2 eta0^2 / (q^2 (1 + c^2))") {
  const Material m = mat(0.9, 0.3, 0.5);
  const AsymptoticFunction F(m);
  const double e = eta0(m), c = abs_cot_gamma0(m), q = m.q;
  const double lead = -2 * e * e / (q * q * (1 + c * c));
  for (double a : {1e-6, 1e-9, 1e-12}) CHECK(a * F.f_alpha(a) == Approx(lead).epsilon(5 * a + 1e-14));
  CHECK(F.f(1.0 + 1e-12) < -1e9);
  CHECK_THROWS_AS(F.f(1.0), InvalidParameter);
  CHECK_THROWS_AS(F.f(std::nan("")), InvalidParameter);
}

TEST_CASE("Eq. (26): f -> (1+eps)^2 mu^2/2 - (1-eps^2)/2 with the 1/x term e Q pi/(2c)") {
  for (double mu : {0.1, mu2(0.9), 0.5}) {
    const Material m = mat(0.9, mu, 0.5);
    const AsymptoticFunction F(m);
    const double L = 0.5 * 1.9 * 1.9 * mu * mu - 0.5 * (1 - 0.81);
    CHECK(F.limit_large_x() == Approx(L).margin(1e-16));
    // f(x) - L = a1/x + a2/x^2 + O(1/x^3) with (expanding arctan(y)/y = pi/(2y) - 1/y^2 + ...)
    // a2 = -2 e^2/c^4 - 2 e^2/(c q)^2. f is a double of magnitude ~|L|, so f - L carries ulp(L) x/a1 ~ 3e-9
    // relative at x = 1e8; 1e-7 covers that and the O(1/x^2) remainder.
    const double e = eta0(m), c = F.c(), a2 = -2 * e * e / std::pow(c, 4) - 2 * e * e / (c * c * 0.16);
    for (double x : {1e6, 1e8})
      CHECK(x * (F.f(x) - F.limit_large_x()) == Approx(F.large_x_coefficient() + a2 / x).epsilon(1e-7));
  }
}

TEST_CASE("The zero-count argument: Phi = F'(y)/y strictly decreasing and of the sign of F' (50 digits)") {
  for (const auto& m : materials) {
    if (m.mu == infinity) continue;
    const AsymptoticFunction F(m);
    const double c = F.c();
    double prev = infinity;
    for (double a : alpha_grid()) {
      const double phi = F.fold_indicator(a);
      // Non-increasing in double (at large alpha Phi -> 2L flattens below one ulp); strictly at moderate alpha.
      CHECK(phi <= prev);
      if (a < 1e4) CHECK(phi < prev);
      prev = phi;
      // F(alpha) = (1 + c^2 (1 + alpha)) f; dF/dalpha has the sign of F'(y) (y increasing in alpha).
      if (a > 1e18) continue;
      const mpref::mp A(a), h = A * mpref::mp("1e-20");
      auto Fm = [&](const mpref::mp& al) { return (1 + mpref::mp(c) * c * (1 + al)) * mpref::f_alpha(P(m), al); };
      const mpref::mp dF = (Fm(A + h) - Fm(A - h)) / (2 * h);
      if (std::abs(phi) > 1e-12 * (std::abs(2 * F.limit_large_x()) + 1)) CHECK((dF > 0) == (phi > 0));
    }
  }
}

TEST_CASE("Zeros are sign changes of the 50-digit Eq. (23), and a dense scan finds no others") {
  for (const auto& m : materials) {
    const AsymptoticState st = asymptotic_state(m);
    INFO("eps=" << m.eps << " mu=" << m.mu << " beta0=" << m.beta0);
    for (const auto& z : st.zeros) {
      const double lo = z.alpha * (1 - 1e-11), hi = z.alpha * (1 + 1e-11);
      const auto flo = mpref::f_alpha(P(m), mpref::mp(lo)), fhi = mpref::f_alpha(P(m), mpref::mp(hi));
      CHECK((flo < 0) != (fhi < 0));
      CHECK((fhi > 0) == (z.stability == Stability::stable));  // stable: f goes from - to +
      CHECK(z.k == Approx(m.q * z.alpha).epsilon(1e-15));
    }
    // Independent count: sign changes of the mp function on a fine geometric grid (where zeros are separated
    // by more than the grid ratio 1.01, which holds for these materials).
    int changes = 0;
    mpref::mp prev = mpref::f_alpha(P(m), mpref::mp(1e-12));
    for (double l = std::log(1e-12); l < std::log(1e30); l += 0.05) {
      const mpref::mp cur = mpref::f_alpha(P(m), mpref::mp(std::exp(l)));
      if ((cur < 0) != (prev < 0)) ++changes;
      prev = cur;
    }
    CHECK(changes == static_cast<int>(st.zeros.size()));
  }
}

TEST_CASE("Phases at eps = 0.9, beta0 = 0.5 and the critical ratio is the unstable zero") {
  CHECK(asymptotic_state(mat(0.9, 0.05, 0.5)).phase == Phase::smooth);
  const AsymptoticState mid = asymptotic_state(mat(0.9, 0.15, 0.5));
  REQUIRE(mid.phase == Phase::intermediate);
  REQUIRE(mid.zeros.size() == 2);
  CHECK(mid.zeros[0].stability == Stability::stable);
  CHECK(mid.zeros[1].stability == Stability::unstable);
  CHECK(*mid.critical_ratio == mid.zeros[1].k);
  CHECK(asymptotic_state(mat(0.9, 0.5, 0.5)).phase == Phase::rough);
  CHECK(asymptotic_state(mat(0.9, 0.0, 0.5)).zeros.empty());
  CHECK_THROWS_AS(asymptotic_state(mat(1.5, 0.5, 0.5)), InvalidParameter);
  CHECK_THROWS_AS(asymptotic_state(mat(0.5, 0.5, -1.0)), InvalidParameter);
  CHECK_THROWS_AS(asymptotic_state(mat(0.5, 0.5, 0.5, 0.7)), InvalidParameter);
  Material floor = mat(0.5, 0.5, 0.5);
  floor.beta_min = 0.0;
  CHECK_THROWS_AS(AsymptoticFunction(floor), InvalidParameter);
}

// ---- Consistency with Eq. (18) by a separate route: the rates in the integral form of the model statement
// (docs/phase.md), by Gauss-Kronrod quadrature. a_T = (1/nu) T^(-3/2) dT_tr/dt, a_R likewise.
namespace {
struct Rates {
  double aT, aR;
};
Rates rates_quadrature(const Material& m, double alpha) {
  const double e0 = eta0(m), q = m.q;
  auto eta = [&](double phi) {
    if (std::isinf(m.mu)) return e0;
    return std::min(e0, (1 + m.eps) * m.mu / std::tan(phi) / (2 * std::sqrt(1 + alpha)));
  };
  auto gT = [&](double phi) {
    const double s = std::sin(phi), c = std::cos(phi), h = eta(phi);
    return 2 * s * c * (-(1 - m.eps * m.eps) / 2 * c * c + 2 * h * (h * (1 + alpha) - 1) * s * s);
  };
  auto gR = [&](double phi) {
    const double s = std::sin(phi), c = std::cos(phi), h = eta(phi);
    return 2 * s * c * (2 * h * (h * (1 + alpha) / q - alpha) * s * s);
  };
  // Split at the kink of eta (sticking/sliding boundary) so the quadrature sees smooth pieces.
  double kink = std::isinf(m.mu) ? 0.0 : std::atan((1 + m.eps) * m.mu / (2 * e0 * std::sqrt(1 + alpha)));
  using GK = boost::math::quadrature::gauss_kronrod<double, 61>;
  auto integ = [&](auto g) {
    return (kink > 0 ? GK::integrate(g, 0.0, kink, 12, 1e-14) : 0.0) + GK::integrate(g, kink, std::numbers::pi / 2, 12, 1e-14);
  };
  return {integ(gT), integ(gR)};
}
}  // namespace

TEST_CASE("f = 2 (k a_T - a_R)/k with a_T, a_R from the quadrature route of Eq. (18)") {
  for (const auto& m : {mat(0.9, 0.15, 0.5), mat(0.3, 0.2, 0.5), mat(0.9, infinity, 0.5), mat(0.97, 0.1232, -0.99)}) {
    const AsymptoticFunction F(m);
    for (double a : {1e-3, 0.1, 1.0, 10.0, 300.0}) {
      const Rates r = rates_quadrature(m, a);
      const double k = m.q * a;
      // Quadrature to 1e-14 relative of integrands O(1); the combination loses up to 1/k near k -> 0.
      CHECK(F.f_alpha(a) == Approx(2 * (k * r.aT - r.aR) / k).epsilon(1e-10).margin(1e-11 / k));
    }
  }
}

TEST_CASE("Long-time integration of the cooling equations ends on the stable zero, or R survives") {
  // dT/dtau = T^(3/2) a_T, dR/dtau = T^(3/2) a_R. In s with ds = sqrt(T) dtau and l = ln T:
  // dl/ds = a_T(alpha), dk/ds = a_R - k a_T (k = R/T, alpha = k/q); R0 = 0 is k0 = 0 exactly. Rates from the
  // closed form (18) written here independently of the library.
  auto run = [](const Material& m, double k0, double s_end) {
    const double e0 = eta0(m), c = abs_cot_gamma0(m), q = m.q;
    auto rhs = [&](const std::vector<double>& z, std::vector<double>& dz, double) {
      const double k = z[1], al = k / q, x2 = 1 + al, y = c * std::sqrt(x2);
      const double A = 1 / (1 + y * y) + (y == 0 ? 1.0 : std::atan(y) / y);
      const double hh = x2 / (1 + y * y);
      const double aT = -(1 - m.eps * m.eps) / 4 + e0 * e0 * hh - e0 / 2 * A;
      const double aR = e0 / (2 * q) * (2 * e0 * hh - k * A);
      dz[0] = aT;
      dz[1] = aR - k * aT;
    };
    std::vector<double> z{0.0, k0};
    using namespace boost::numeric::odeint;
    integrate_adaptive(make_controlled(1e-11, 1e-11, runge_kutta_dopri5<std::vector<double>>()), rhs, z, 0.0, s_end, 0.01);
    return std::vector<double>{z[0], std::log(z[1]) + z[0]};  // ln T, ln R
  };
  SECTION("rough: R0 = 0 (1e-30) ends on the unique zero") {
    const Material m = mat(0.9, 0.5, 0.5);
    const auto z = run(m, 0.0, 4000.0);
    CHECK(std::exp(z[1] - z[0]) == Approx(asymptotic_state(m).zeros[0].k).epsilon(1e-6));
  }
  SECTION("intermediate: below the unstable zero -> stable zero; above it -> R survives") {
    const Material m = mat(0.9, 0.15, 0.5);
    const auto st = asymptotic_state(m);
    const auto z = run(m, 0.0, 4000.0);
    CHECK(std::exp(z[1] - z[0]) == Approx(st.zeros[0].k).epsilon(1e-6));
    const auto z2 = run(m, 1.05 * *st.critical_ratio, 4000.0);
    CHECK(std::exp(z2[1] - z2[0]) > 1e3 * *st.critical_ratio);  // ratio runs away
    const auto z3 = run(m, 1.05 * *st.critical_ratio, 8000.0);
    CHECK(std::abs(z3[1] - z2[1]) < 1e-2);  // and R is on a plateau: ln R changes < 1% over s 4000 -> 8000
  }
  SECTION("smooth: R on a plateau") {
    const Material m = mat(0.3, 0.2, 0.5);
    REQUIRE(asymptotic_state(m).zeros.empty());
    const auto z1 = run(m, 0.0, 400.0), z2 = run(m, 0.0, 800.0);  // k grows like exp(s/4): stay finite
    CHECK(z2[0] < z1[0] - 10);                 // T keeps falling
    CHECK(std::abs(z2[1] - z1[1]) < 1e-3);     // R does not
  }
}

// ---- Consistency with the library's closed-form rates of Eq. (18) (hcs_rates.hpp, written separately).
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/integrators.hpp"

TEST_CASE("f has the sign and the zeros of (k a_T - a_R)/k from hcs_reduced_rates: f = 2 (k a_T - a_R)/k") {
  for (const auto& m : materials) {
    const AsymptoticFunction F(m);
    for (double a : alpha_grid()) {
      if (a > 1e15) continue;  // k a_T and a_R are O(alpha) there and cancel to O(1): the quotient is not accurate
      const ReducedRates r = hcs_reduced_rates(m, a);
      const ReducedRateTerms t = hcs_reduced_rate_terms(m, a);
      const double k = m.q * a;
      const double via_rates = 2 * (k * r.trans - r.rot) / k;
      // Error budget: each rate is accurate to ~1e-15 of its largest term (hcs_rates.hpp); the combination
      // scales those by 2 and 2/k; plus f's own 1e-14 of its terms.
      const double scale_T = std::max({std::abs(t.trans.normal), std::abs(t.trans.production), std::abs(t.trans.friction)});
      const double scale_R = std::max({std::abs(t.rot.normal), std::abs(t.rot.production), std::abs(t.rot.friction)});
      const double tol = 1e-13 * (2 * scale_T + 2 * scale_R / k) + 1e-14 * term_scale(m, a);
      INFO("eps=" << m.eps << " mu=" << m.mu << " beta0=" << m.beta0 << " alpha=" << a);
      CHECK(std::abs(F.f_alpha(a) - via_rates) <= tol);
    }
    // At each zero of f the flow of k stops: a_R = k a_T.
    for (const auto& z : asymptotic_state(m).zeros) {
      const ReducedRates r = hcs_reduced_rates(m, z.alpha);
      CHECK(std::abs(r.rot - z.k * r.trans) <= 1e-12 * (std::abs(r.rot) + std::abs(z.k * r.trans)));
    }
  }
}

TEST_CASE("roughcool::integrate with hcs_reduced_rates to long times: stable zero from R0 = 0, or R survives") {
  // State (ln T, k) in s with ds = sqrt(T) dtau: d lnT/ds = a_T, dk/ds = a_R - k a_T (docs/phase.md).
  auto run = [](const Material& m, double k0, double s_end) {
    OdeProblem p;
    p.dim = 2;
    p.rhs = [m](double, std::span<const double> y, std::span<double> dy) {
      const ReducedRates r = hcs_reduced_rates(m, y[1] / m.q);
      dy[0] = r.trans;
      dy[1] = r.rot - y[1] * r.trans;
    };
    std::vector<double> y0{0.0, k0}, out;
    const std::vector<double> t_out{s_end};
    OdeOptions o;
    o.rtol = 1e-10;
    o.atol = 1e-14;
    integrate(p, 0.0, y0, t_out, o, [&](double, std::span<const double> y) { out.assign(y.begin(), y.end()); });
    return out;  // ln T, k
  };
  {
    const Material m = mat(0.9, 0.5, 0.5);  // rough
    CHECK(run(m, 0.0, 3000.0)[1] == Approx(asymptotic_state(m).zeros[0].k).epsilon(1e-7));
  }
  {
    const Material m = mat(0.9, 0.15, 0.5);  // intermediate
    const auto st = asymptotic_state(m);
    CHECK(run(m, 0.0, 3000.0)[1] == Approx(st.zeros[0].k).epsilon(1e-7));
    CHECK(run(m, 0.95 * *st.critical_ratio, 3000.0)[1] == Approx(st.zeros[0].k).epsilon(1e-7));
    // Above the unstable zero: ln R = ln k + ln T reaches a plateau.
    const auto a = run(m, 1.05 * *st.critical_ratio, 1000.0), b = run(m, 1.05 * *st.critical_ratio, 2000.0);
    // T keeps decaying: at large k, a_T -> L/2 (Eq. 26) = -0.027 here, so ln T drops by ~27 over s = 1000.
    CHECK(b[0] - a[0] == Approx(1000 * AsymptoticFunction(m).limit_large_x() / 2).epsilon(0.02));
    CHECK(std::abs((std::log(b[1]) + b[0]) - (std::log(a[1]) + a[0])) < 1e-3);  // R does not
  }
  {
    const Material m = mat(0.3, 0.2, 0.5);  // smooth
    const auto a = run(m, 0.0, 400.0), b = run(m, 0.0, 800.0);
    CHECK(b[0] < a[0] - 50);
    CHECK(std::abs((std::log(b[1]) + b[0]) - (std::log(a[1]) + a[0])) < 1e-3);
  }
}

#include "roughcool/theory/cooling.hpp"

TEST_CASE("The cooling integrator (cool, Eq. 18) to tau = 1e100 ends where the zeros of f say") {
  // T decays like tau^-2, so tau = 1e100 is ~230 e-folds of the ratio flow in s = ln tau: far past any transient.
  // Outputs every decade: with only {1e50, 1e100} a trial step of the integrator overflows R/(qT) and cool()
  // throws "alpha = inf".
  const std::vector<double> tau = log_spaced(1.0, 1e100, 101);
  const CoolingOptions o;  // full model, rtol 1e-10
  auto ratio = [](const CoolingPoint& p) { return p.R / p.T; };
  {
    const Material m = mat(0.9, 0.5, 0.5);  // rough
    const auto r = cool(m, 1.0, 0.0, tau, o);
    CHECK(ratio(r.points.back()) == Approx(asymptotic_state(m).zeros[0].k).epsilon(1e-8));
  }
  {
    const Material m = mat(0.9, 0.15, 0.5);  // intermediate
    const auto st = asymptotic_state(m);
    CHECK(ratio(cool(m, 1.0, 0.0, tau, o).points.back()) == Approx(st.zeros[0].k).epsilon(1e-8));
    CHECK(ratio(cool(m, 1.0, 0.95 * *st.critical_ratio, tau, o).points.back()) == Approx(st.zeros[0].k).epsilon(1e-8));
    const auto up = cool(m, 1.0, 1.05 * *st.critical_ratio, tau, o);
    CHECK(ratio(up.points.back()) > 1e100);                                       // R/T unbounded
    CHECK(up.points.back().R == Approx(up.points[50].R).epsilon(1e-8));             // R on a plateau
  }
  {
    const Material m = mat(0.3, 0.2, 0.5);  // smooth (paper Fig. 3 parameters)
    REQUIRE(asymptotic_state(m).zeros.empty());
    const auto r = cool(m, 1.0, 0.0, tau, o);
    CHECK(ratio(r.points.back()) > 1e100);
    CHECK(r.points.back().R == Approx(r.points[50].R).epsilon(1e-8));
  }
}

TEST_CASE("mu >= 1e154 (mu^2 overflows) gives the mu -> inf answer, Eq. (24) (regression: no bracket of max F)") {
  // Eq. (23) differs from its mu = inf form by O(cot^2(gamma0) x^2) ~ 1/mu^2, far below rounding here.
  for (double eps : {0.0, 0.5, 0.9, 1.0}) {
    for (double mu : {1e154, 1e200, 1e300, std::numeric_limits<double>::max()}) {
      const Material m{eps, mu, 0.5, -1.0, 0.4};
      Material inf = m;
      inf.mu = infinity;
      INFO("eps = " << eps << " mu = " << mu);
      const AsymptoticState st = asymptotic_state(m);
      REQUIRE(st.zeros.size() == 1);
      CHECK(st.phase == Phase::rough);
      CHECK(st.zeros[0].k == Approx(closed_form_ratio_mu_inf(inf)).epsilon(1e-13));
      CHECK(st.zeros[0].stability == Stability::stable);
    }
  }
}

TEST_CASE("asymptotic_state: elastic spheres with mu below 1e-154 have k proportional to mu, as above it") {
  // Regression: eps = 1, mu = 1e-155 ... 1e-300 ended in "no alpha with f < 0 near x = 1" (eta0^2 ~ mu^2 underflows).
  // Where the full solution exists, k / mu is one constant from mu = 1e-10 to 1e-150; below, the same constant.
  const auto k_of = [](double mu) {
    const AsymptoticState st = asymptotic_state(Material{1.0, mu, 0.5, -1, 0.4});
    REQUIRE(st.zeros.size() == 1);
    CHECK(st.phase == Phase::rough);
    return st.zeros.front().k;
  };
  const double c = k_of(1e-10) / 1e-10;
  for (double mu : {1e-50, 1e-100, 1e-150}) CHECK(k_of(mu) / mu == Approx(c).epsilon(1e-9));
  for (double mu : {1e-155, 1e-200, 1e-300}) CHECK(k_of(mu) / mu == Approx(c).epsilon(1e-9));
}
