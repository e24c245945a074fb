// Cooling curves: every reference is independent of the integrator under test - Haff's exact law, the closed form
// of Eq. (24), the late-time law of Eq. (22), another method at much tighter tolerance, and scale invariance.
#include "roughcool/theory/cooling.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/collision.hpp"  // abs_cot_gamma0, Eq. (6)

using namespace roughcool;

namespace {

double max_rel_error(const CoolingResult& a, const CoolingResult& ref, bool include_R = true) {
  double e = 0;
  REQUIRE(a.points.size() == ref.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    e = std::max(e, std::abs(a.points[i].T / ref.points[i].T - 1));
    if (include_R && ref.points[i].R > 0) e = std::max(e, std::abs(a.points[i].R / ref.points[i].R - 1));
  }
  return e;
}

CoolingOptions opts(OdeMethod m, double rtol, CoolingModel model = CoolingModel::full) {
  CoolingOptions o;
  o.method = m;
  o.rtol = rtol;
  o.model = model;
  o.rk4_step = 1e-3;
  return o;
}

}  // namespace

TEST_CASE("cooling: smooth spheres follow Haff's law to 1e-10 out to tau = 1e8, with every method") {
  // mu = 0: no tangential impulse, so T obeys dT/dtau = -(1-eps^2)/4 T^{3/2} exactly and R stays R0.
  const Material smooth{0.9, 0.0, 0.5, -1.0, 0.4};
  const auto taus = log_spaced(1e-3, 1e8, 45);
  for (OdeMethod method : all_ode_methods) {
    for (double R0 : {0.0, 0.7}) {
      INFO(enum_name(method) << " R0 = " << R0);
      const auto r = cool(smooth, 1.0, R0, taus, opts(method, std::max(1e-11, min_rtol(method))));
      double err = 0, errR = 0;
      for (const auto& p : r.points) {
        err = std::max(err, std::abs(p.T / haff_temperature(0.9, 1.0, p.tau) - 1));
        errR = std::max(errR, R0 > 0 ? std::abs(p.R / R0 - 1) : std::abs(p.R));
      }
      CHECK(err <= 1e-10);
      CHECK(errR <= 1e-10);
    }
  }
}

TEST_CASE("cooling: small positive R0 starts right (against RK4 in natural variables)") {
  // Reference: classical RK4 on (T, R) themselves with the closed-form rates, steps of 1e-9 from tau = 0 - no
  // logarithms, no Taylor start. For R0 << 0.095 tau_s the production of spin dominates the first step; a Taylor
  // series in ln(R/T) was 16 % off at tau = 1e-7 for R0 = 1e-8 and failed below 1e-9.
  const Material m{0.9, 0.5, 0.5, -1.0, 0.4};
  const std::vector<double> taus{1e-7, 1e-6, 1e-5, 1e-4};
  for (double R0 : {1e-12, 3e-9, 1e-8, 1e-6}) {
    const auto r = cool(m, 1.0, R0, taus, opts(OdeMethod::gsl_rk8pd, 1e-10));
    double T = 1.0, R = R0, tau = 0.0;
    const double h = 1e-9;
    for (std::size_t i = 0; i < taus.size(); ++i) {
      while (tau < taus[i] * (1 - 1e-12)) {
        const auto f = [&](double t, double rr) {
          const HcsRates a = hcs_rates(m, t, rr);
          return std::pair{a.dT_dtau, a.dR_dtau};
        };
        const auto [a1, b1] = f(T, R);
        const auto [a2, b2] = f(T + 0.5 * h * a1, R + 0.5 * h * b1);
        const auto [a3, b3] = f(T + 0.5 * h * a2, R + 0.5 * h * b2);
        const auto [a4, b4] = f(T + h * a3, R + h * b3);
        T += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        R += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
        tau += h;
      }
      INFO("R0 = " << R0 << " tau = " << taus[i]);
      CHECK(r.points[i].T == Approx(T).epsilon(1e-9));
      CHECK(r.points[i].R == Approx(R).epsilon(1e-8));
    }
  }
}

TEST_CASE("cooling: at mu = inf the ratio R/T converges to Eq. (24)") {
  // Huthmann & Zippelius, PRE 56, R6275 (1997); paper Eq. (24): k = X + sqrt(X^2 + 1).
  for (const Material m : {Material{0.9, infinity, 0.5, -1, 0.4}, Material{0.5, infinity, -0.3, -1, 0.4},
                           Material{0.99, infinity, 0.9, -1, 0.25}}) {
    const double e0 = eta0(m), q = m.q;
    const double X = q / (2 * e0 * e0) *
                     ((1 - m.eps * m.eps) / 4 + e0 * e0 * (1 - q * q) / (q * q) - e0 * (1 - q) / q);
    const double k_expected = X + std::sqrt(X * X + 1);
    const std::vector<double> taus{1e8, 1e10, 1e12};
    const auto r = cool(m, 1.0, 0.0, taus, opts(OdeMethod::cvode_bdf, 2e-11));
    CHECK(r.points.back().R / r.points.back().T == Approx(k_expected).epsilon(1e-9));
  }
}

TEST_CASE("cooling: rk4 shows order 4 on the full equations") {
  // Error against a tight cvode-bdf reference; halving the step divides it by 2^4 = 16.
  const Material m{0.9, 0.5, 0.5, -1, 0.4};
  const std::vector<double> taus{1.0, 10.0, 1e3, 1e5};
  const auto ref = cool(m, 1.0, 0.3, taus, opts(OdeMethod::gsl_rk8pd, 1e-13));
  std::vector<double> errors;
  for (double h : {0.2, 0.1, 0.05}) {
    auto o = opts(OdeMethod::rk4, 1e-6);
    o.rk4_step = h;
    errors.push_back(max_rel_error(cool(m, 1.0, 0.3, taus, o), ref));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    INFO("errors " << errors[i - 1] << " -> " << errors[i]);
    CHECK(order == Approx(4.0).margin(0.25));
  }
}

TEST_CASE("cooling: every adaptive method meets its tolerance against another method at its tightest") {
  // Fig. 2 (rough phase), Fig. 3 (smooth phase: R/T grows like tau^2) and an intermediate-phase start with spin.
  struct Scene {
    Material m;
    double R0;
  };
  const std::vector<Scene> scenes{{{0.9, 0.5, 0.5, -1, 0.4}, 0.0},
                                  {{0.3, 0.2, 0.5, -1, 0.4}, 0.0},
                                  {{0.87, 0.25, 0.43, -1, 0.4}, 2.0},
                                  {{0.3, 0.2, 0.5, -0.9, 0.4}, 0.0}};
  const auto taus = log_spaced(1e-2, 1e8, 31);
  for (const auto& sc : scenes) {
    const auto ref_adams = cool(sc.m, 1.0, sc.R0, taus, opts(OdeMethod::cvode_adams, 1e-12));
    const auto ref_rk8 = cool(sc.m, 1.0, sc.R0, taus, opts(OdeMethod::gsl_rk8pd, 1e-13));
    // the two references agree with each other far below the tolerances tested
    const double ref_diff = max_rel_error(ref_adams, ref_rk8);
    INFO("references differ by " << ref_diff);
    CHECK(ref_diff <= 1e-11);
    for (OdeMethod method :
         {OdeMethod::cvode_bdf, OdeMethod::cvode_adams, OdeMethod::gsl_rk8pd, OdeMethod::gsl_msbdf}) {
      const auto& ref = method == OdeMethod::gsl_rk8pd ? ref_adams : ref_rk8;
      for (double rtol : {1e-6, 1e-8, 1e-10}) {
        INFO(enum_name(method) << " rtol " << rtol << " eps " << sc.m.eps);
        CHECK(max_rel_error(cool(sc.m, 1.0, sc.R0, taus, opts(method, rtol)), ref) <= rtol);
      }
    }
  }
}

TEST_CASE("cooling: at small mu R approaches its plateau like 1/tau with the coefficient of Eq. (22)") {
  // Eq. (22): sqrt(R) = c + C / tau, C = 4 (1+beta0) pi delta sqrt(q) / ((1-eps^2)^2 (1+q)), leading order in delta.
  const Material m{0.3, 1e-3, 0.5, -1, 0.4};
  const double cot0 = abs_cot_gamma0(m), delta = std::atan(1 / cot0);
  const double C22 = 4 * (1 + m.beta0) * std::numbers::pi * delta * std::sqrt(m.q) /
                     (std::pow(1 - m.eps * m.eps, 2) * (1 + m.q));
  const double tau = 1e7;
  const std::vector<double> taus{tau, 2 * tau, 4 * tau};
  const auto r = cool(m, 1.0, 1.0, taus, opts(OdeMethod::gsl_rk8pd, 1e-13));
  const double f1 = std::sqrt(r.points[0].R), f2 = std::sqrt(r.points[1].R), f4 = std::sqrt(r.points[2].R);
  // for c + C/tau the successive differences halve
  CHECK((f1 - f2) / (f2 - f4) == Approx(2.0).epsilon(1e-4));
  const double C = (f1 - f2) * 2 * tau;  // c + C/tau - c - C/(2 tau) = C/(2 tau)
  // the full equations differ from Eq. (21) at relative order delta (~1e-3 here)
  CHECK(C == Approx(C22).epsilon(5 * delta));
}

TEST_CASE("cooling: T0 scaling - hard spheres have no intrinsic energy scale") {
  // T(tau; T0, R0) = T0 T(sqrt(T0) tau; 1, R0/T0): an independent route to the same curve.
  const Material m{0.8, 0.3, 0.2, -1, 0.4};
  const double T0 = 37.0;
  const std::vector<double> taus{0.01, 1.0, 100.0, 1e4};
  std::vector<double> scaled;
  for (double t : taus) scaled.push_back(std::sqrt(T0) * t);
  const auto a = cool(m, T0, 3.0 * T0, taus, opts(OdeMethod::cvode_bdf, 2e-11));
  const auto b = cool(m, 1.0, 3.0, scaled, opts(OdeMethod::cvode_bdf, 2e-11));
  for (std::size_t i = 0; i < taus.size(); ++i) {
    CHECK(a.points[i].T / T0 == Approx(b.points[i].T).epsilon(1e-10));
    CHECK(a.points[i].R / T0 == Approx(b.points[i].R).epsilon(1e-10));
  }
}

TEST_CASE("cooling: R0 = 0 exactly starts the rotation at the rate of Eq. (18)") {
  // for tiny tau, R = a_R(0) tau (T0 = 1); compare with the integrated curve at tau where the series is not used
  const Material m{0.9, 0.5, 0.5, -1, 0.4};
  const std::vector<double> taus{0.0, 1e-9, 1e-5};
  const auto r = cool(m, 1.0, 0.0, taus, opts(OdeMethod::gsl_rk8pd, 1e-12));
  CHECK(r.points[0].R == 0.0);
  // d^2R/dtau^2 is O(1), so R(1e-5)/1e-5 differs from R'(0) by O(1e-5)
  const double slope = r.points[2].R / 1e-5;
  const double slope_tiny = r.points[1].R / 1e-9;
  CHECK(slope == Approx(slope_tiny).epsilon(1e-4));
  CHECK(slope_tiny > 0);
}

TEST_CASE("cooling: auto picks the cheapest model whose error bound meets the tolerance") {
  const std::vector<double> taus{1.0, 1e3, 1e6};
  SECTION("exactly smooth spheres are solved in closed form") {
    const auto r = cool({0.9, 0.0, 0.5, -1, 0.4}, 1.0, 0.5, taus, opts(OdeMethod::cvode_bdf, 1e-10, CoolingModel::automatic));
    CHECK(r.model == CoolingModel::smooth);
    CHECK(r.model_error_bound == 0.0);
  }
  SECTION("Fig. 2 needs the full equations") {
    const auto r = cool({0.9, 0.5, 0.5, -1, 0.4}, 1.0, 0.0, taus, opts(OdeMethod::cvode_bdf, 1e-6, CoolingModel::automatic));
    CHECK(r.model == CoolingModel::full);
  }
  SECTION("tiny mu with spin: the small-mu model, and its bound holds against the full equations") {
    const Material m{0.3, 1e-9, 0.5, -1, 0.4};
    const auto r = cool(m, 1.0, 1.0, taus, opts(OdeMethod::cvode_bdf, 1e-6, CoolingModel::automatic));
    CHECK(r.model != CoolingModel::full);
    const auto full = cool(m, 1.0, 1.0, taus, opts(OdeMethod::gsl_rk8pd, 1e-12));
    CHECK(max_rel_error(r, full) <= r.model_error_bound + 1e-11);
    CHECK(r.model_error_bound <= 1e-6);
  }
  SECTION("R0 = 0 with rotation produced: no cheap model applies") {
    CHECK(std::isinf(model_error_bound(CoolingModel::small_mu, {0.3, 1e-9, 0.5, -1, 0.4}, 1.0, 0.0, 1e6)));
  }
  SECTION("the bound of the small-mu model holds where it is loose too") {
    const Material m{0.3, 0.01, 0.5, -1, 0.4};
    auto o = opts(OdeMethod::cvode_bdf, 1e-10, CoolingModel::small_mu);
    const auto r = cool(m, 1.0, 1.0, taus, o);
    const auto full = cool(m, 1.0, 1.0, taus, opts(OdeMethod::gsl_rk8pd, 1e-12));
    CHECK(max_rel_error(r, full) <= r.model_error_bound);
  }
}

TEST_CASE("cooling: bad input is rejected with the parameter's name") {
  const Material m{0.9, 0.5, 0.5, -1, 0.4};
  const std::vector<double> ok{1.0, 2.0};
  CHECK_THROWS_WITH(cool(m, 0.0, 0.0, ok, {}), Catch::Contains("T0"));
  CHECK_THROWS_WITH(cool(m, 1.0, -1.0, ok, {}), Catch::Contains("R0"));
  const std::vector<double> bad{1.0, 1.0};
  CHECK_THROWS_WITH(cool(m, 1.0, 0.0, bad, {}), Catch::Contains("tau"));
  const std::vector<double> nan{1.0, std::nan("")};
  CHECK_THROWS_AS(cool(m, 1.0, 0.0, nan, {}), InvalidParameter);
  CHECK_THROWS_WITH(cool({1.1, 0.5, 0.5, -1, 0.4}, 1.0, 0.0, ok, {}), Catch::Contains("eps"));
  CoolingOptions o;
  o.rtol = 0;
  CHECK_THROWS_WITH(cool(m, 1.0, 0.0, ok, o), Catch::Contains("rtol"));
}

TEST_CASE("cooling: sparse output times far apart do not overflow (regression: alpha = inf at tau = 1e50)") {
  // Reported by the phase work: with outputs only at {1e50, 1e100} a trial step overshot to R/T = inf.
  // Above the unstable zero R/T grows without bound; the smooth-phase growth is R/T ~ tau^2.
  const Material m{0.9, 0.15, 0.5, -1, 0.4};
  const std::vector<double> taus{1e50, 1e100};
  for (OdeMethod method : {OdeMethod::gsl_rk8pd, OdeMethod::cvode_bdf}) {
    const auto r = cool(m, 1.0, 10.87, taus, opts(method, 1e-8));
    const auto dense = cool(m, 1.0, 10.87, log_spaced(1.0, 1e100, 101), opts(method, 1e-8));
    INFO(enum_name(method));
    CHECK(r.points.back().R == Approx(dense.points.back().R).epsilon(1e-6));
    CHECK(r.points.back().T == Approx(dense.points.back().T).epsilon(1e-6));
  }
}

namespace {

// The conservative limit eps = 1, mu = inf, beta0 = 1 in closed form. There eta = q/(1+q) at every impact angle,
// so Eq. (18) reduces to dT/dtau = -dR/dtau = c sqrt(T) (R - T), c = q/(1+q)^2: T + R = S is conserved, and
// u = sqrt(T) obeys du/dtau = c (u_inf^2 - u^2), u_inf^2 = S/2 (equipartition). For u0 > u_inf:
//   u(tau) = u_inf coth(c u_inf tau + acoth(u0/u_inf)),
// and R = S - T = u_inf^2 (1 - 1/sinh^2(z)) with z the argument of coth.
struct ConservativeExact {
  double q, T0, R0;
  double S() const { return T0 + R0; }
  double u_inf() const { return std::sqrt(S() / 2); }
  double z(double tau) const {
    const double c = q / ((1 + q) * (1 + q)), r = std::sqrt(T0) / u_inf();
    return c * u_inf() * tau + 0.5 * std::log((r + 1) / (r - 1));
  }
  double T(double tau) const { return u_inf() * u_inf() * (1 + 1 / std::pow(std::sinh(z(tau)), 2)); }
  double R(double tau) const { return S() - T(tau); }
};

}  // namespace

TEST_CASE("cooling: the conservative limit keeps T + R and relaxes to equipartition, in milliseconds at any tau") {
  // Regression: the fixed point made the integration stiff - 13-16 s and a failure at tau_max >= 1e10 with every
  // method, 8.7 s and an error of 3e-9 against rtol 1e-10 at 1e8.
  const Material m{1.0, infinity, 1.0, -1.0, 0.4};
  const ConservativeExact exact{0.4, 1.0, 0.0};
  for (double tau_max : {1e8, 1e10, 1e100, 1e300}) {
    for (OdeMethod method : {OdeMethod::gsl_rk8pd, OdeMethod::cvode_bdf, OdeMethod::cvode_adams, OdeMethod::gsl_msbdf}) {
      INFO(enum_name(method) << " tau_max = " << tau_max);
      const auto taus = log_spaced(0.1, tau_max, 61);
      CoolingOptions o;
      o.method = method;
      o.rtol = 1e-10;
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = cool(m, 1.0, 0.0, taus, o);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      double err = 0, drift = 0;
      for (const auto& p : r.points) {
        err = std::max({err, std::abs(p.T / exact.T(p.tau) - 1), std::abs(p.R / exact.R(p.tau) - 1)});
        drift = std::max(drift, std::abs(p.T + p.R - exact.S()));
      }
      CHECK(err <= 1e-10);
      CHECK(drift <= 1e-10);
      CHECK(r.points.back().T == Approx(0.5).epsilon(1e-10));
      CHECK(ms < 100);  // a few ms; the bound leaves room for a loaded machine
    }
  }
}

TEST_CASE("cooling: a fixed point reached early ends on Eq. (24) and Haff's law at tau = 1e140") {
  // mu = inf: the ratio settles on Eq. (24), after which T follows Haff's law with the rate at that ratio; the
  // curve from a dense run to 1e8 must continue into the closed-form tail without a seam.
  const Material m{0.9, infinity, 0.5, -1.0, 0.4};
  const double k24 = closed_form_ratio_mu_inf(m);
  CoolingOptions o;
  o.rtol = 1e-10;
  const std::vector<double> taus{1e4, 1e8, 1e140};
  const auto r = cool(m, 1.0, 0.0, taus, o);
  CHECK(r.fixed_point_from_tau < 1e8);
  for (const auto& p : r.points) CHECK(p.R / p.T == Approx(k24).epsilon(1e-10));
  // Haff's law at the fixed point: T^{-1/2} grows by -a_T(k24/q) (tau2 - tau1)/2 exactly.
  const double aT = hcs_reduced_rates(m, k24 / m.q).trans;
  const double predicted = 1 / std::sqrt(r.points[1].T) - aT * (1e140 - 1e8) / 2;
  CHECK(1 / std::sqrt(r.points[2].T) == Approx(predicted).epsilon(1e-10));
}

TEST_CASE("cooling: results a double cannot hold are refused naming the time, not written as 0 or inf") {
  // Regressions: tau_max = 1e300 ended in "non-finite or negative temperature" (T ~ 1e-600 on Haff's law);
  // T0 = 1e-300 printed R/T = 0 (R ~ 1e-447); mu = 1e-200 failed on "y0[1] = -inf" (spin production ~ mu^2).
  const Material m{0.9, 0.5, 0.5, -1, 0.4};
  const std::vector<double> late{1.0, 1e300};
  CHECK_THROWS_WITH(cool(m, 1.0, 0.0, late, {}), Catch::Contains("T(tau = 1e+300)") && Catch::Contains("allowed"));
  const std::vector<double> early{1e-3, 1.0};
  CHECK_THROWS_WITH(cool(m, 1e-300, 0.0, early, {}), Catch::Contains("R(tau = 0.001)"));
  CHECK_THROWS_WITH(cool({0.9, 1e-200, 0.5, -1, 0.4}, 1.0, 0.0, early, {}), Catch::Contains("grows like mu^2"));
  CHECK_THROWS_AS(cool({0.9, 0.5, 0.5, -1, 1e-200}, 1.0, 0.0, early, {}), InvalidParameter);
  // The error names the input to change: the time, or at the start the extreme input.
  const auto refused = [](const Material& mat, double T0, const std::vector<double>& taus, CoolingOptions o = {}) {
    try {
      (void)cool(mat, T0, 0.0, taus, o);
    } catch (const InvalidParameter& e) {
      return e.name();
    }
    return std::string("nothing refused");
  };
  CHECK(refused(m, 1.0, late) == "tau");
  CHECK(refused(m, 1e-300, early) == "T0");
  CHECK(refused({0.9, 1e-200, 0.5, -1, 0.4}, 1.0, early) == "mu");
  CHECK(refused({0.9, 0.5, 0.5, -1, 1e-200}, 1.0, early) == "q");
  // The smooth model's limit is Haff's law solved for T = e^-708: tau = (e^354 - 1)/c, c = (1 - eps^2)/8.
  CoolingOptions smooth;
  smooth.model = CoolingModel::smooth;
  const double tau_limit = std::expm1(354.0) / ((1.0 - 0.81) / 8.0);
  CHECK(refused(m, 1.0, {1.0, 0.99 * tau_limit}, smooth) == "nothing refused");
  CHECK(refused(m, 1.0, {1.0, 1.01 * tau_limit}, smooth) == "tau");
  // Where the result is representable, tiny scales work: T0 = 1e-300 with R0 > 0 (hard spheres have no energy
  // scale, so T/T0 and R/T0 at tau must equal those at T0 = 1 and sqrt(T0) tau).
  const std::vector<double> t1{1e140, 1e150};
  const std::vector<double> t_unit{1e-10, 1.0};
  const auto tiny = cool(m, 1e-300, 0.3e-300, t1, {});
  const auto unit = cool(m, 1.0, 0.3, t_unit, {});
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(tiny.points[i].T / 1e-300 == Approx(unit.points[i].T).epsilon(1e-9));
    CHECK(tiny.points[i].R / 1e-300 == Approx(unit.points[i].R).epsilon(1e-9));
  }
}

TEST_CASE("cooling: a refused tiny T0 or mu comes with the range that runs, and the range is right") {
  // Regression: the message said "values for which R stays within [1e-307, 1e307]" and gave no range to use.
  const Material m{0.9, 0.5, 0.5, -1, 0.4};
  const std::vector<double> early{1e-3, 1.0};
  double smallest = 0;
  try {
    (void)cool(m, 1e-300, 0.0, early, {});
    FAIL("T0 = 1e-300 was accepted");
  } catch (const InvalidParameter& e) {
    REQUIRE(e.name() == "T0");
    REQUIRE(e.allowed().rfind("[", 0) == 0);
    smallest = std::strtod(e.allowed().c_str() + 1, nullptr);
  }
  REQUIRE(smallest > 1e-300);
  // The bound rounds to three digits; a few per cent either side must run and be refused.
  CHECK_NOTHROW(cool(m, 1.03 * smallest, 0.0, early, {}));
  CHECK_THROWS_AS(cool(m, 0.97 * smallest, 0.0, early, {}), InvalidParameter);
  // Spin production of order mu^2 underflows below mu ~ 1e-154: the floor is said, and it runs at the floor.
  CHECK_THROWS_WITH(cool({0.9, 1e-200, 0.5, -1, 0.4}, 1.0, 0.0, early, {}), Catch::Contains("0 or [1e-150, inf)"));
  CHECK_NOTHROW(cool({0.9, 1e-150, 0.5, -1, 0.4}, 1.0, 0.0, early, {}));
  CHECK_NOTHROW(cool({0.9, 1e-200, 0.5, -1, 0.4}, 1.0, 0.5, early, {}));  // spin given, nothing to make
}

TEST_CASE("cooling: rtol below the floor of its method or above 0.5 is refused, not silently clamped") {
  // Regression: rtol = 1e-20 was accepted and run at 1e-15; 1e-14 was accepted by cvode-bdf and gsl-msbdf, which
  // reach ~1.5e-12, and cvode-adams at 1e-14 ran out of steps after 15 s in the conservative limit to tau = 1e100.
  const Material m{0.9, 0.5, 0.5, -1, 0.4};
  const std::vector<double> taus{1.0, 10.0};
  for (double rtol : {1e-20, 9.9e-16, 0.51}) {
    CoolingOptions o;
    o.rtol = rtol;
    CHECK_THROWS_WITH(cool(m, 1.0, 0.0, taus, o), Catch::Contains("allowed [1e-13, 0.5] with method gsl-rk8pd"));
  }
  for (OdeMethod method : all_ode_methods) {
    INFO(enum_name(method));
    CoolingOptions o;
    o.method = method;
    o.rtol = min_rtol(method);
    CHECK_NOTHROW(cool(m, 1.0, 0.0, taus, o));
    o.rtol = 0.9 * min_rtol(method);
    CHECK_THROWS_WITH(cool(m, 1.0, 0.0, taus, o), Catch::Contains("rtol"));
  }
  CoolingOptions o;
  o.method = OdeMethod::cvode_bdf;
  o.rtol = 1e-14;
  CHECK_THROWS_WITH(cool(m, 1.0, 0.0, taus, o), Catch::Contains("allowed [2e-11, 0.5] with method cvode-bdf (gsl-rk8pd reaches 1e-13)"));
}

TEST_CASE("cooling: each method meets its tightest rtol against the closed forms") {
  // The floors of min_rtol() are measured, so check them against routes that do not use the integrators: Haff's law
  // for smooth spheres (R constant) and the conservative limit in closed form (eps = 1, mu = inf, beta0 = 1).
  const Material smooth{0.9, 0.0, 0.5, -1.0, 0.4};
  const Material conservative{1.0, infinity, 1.0, -1.0, 0.4};
  const ConservativeExact exact{0.4, 1.0, 0.0};
  for (OdeMethod method : {OdeMethod::cvode_bdf, OdeMethod::cvode_adams, OdeMethod::gsl_rk8pd, OdeMethod::gsl_msbdf}) {
    INFO(enum_name(method));
    const auto o = opts(method, min_rtol(method));
    double err = 0;
    for (const auto& p : cool(smooth, 1.0, 0.7, log_spaced(1e-3, 1e8, 61), o).points)
      err = std::max({err, std::abs(p.T / haff_temperature(0.9, 1.0, p.tau) - 1), std::abs(p.R / 0.7 - 1)});
    for (double tau_max : {1e8, 1e100})
      for (const auto& p : cool(conservative, 1.0, 0.0, log_spaced(0.1, tau_max, 61), o).points)
        err = std::max({err, std::abs(p.T / exact.T(p.tau) - 1), std::abs(p.R / exact.R(p.tau) - 1)});
    CHECK(err <= min_rtol(method));
  }
}

TEST_CASE("cooling: a rotational reservoir up to R0 = 1e30 T0 is integrated, beyond it R0 is refused by name") {
  // Regression: R0 = 1e50 failed inside gsl-rk8pd. T is heated in a burst; after it the curve forgets R0, so the
  // late state of R0 = 1e30 matches that of R0 = 1e20 (two independent runs of the burst).
  const Material m{0.9, 0.5, 0.5, -1, 0.4};
  const std::vector<double> taus{1e3, 1e6};
  for (OdeMethod method : {OdeMethod::gsl_rk8pd, OdeMethod::cvode_bdf}) {
    INFO(enum_name(method));
    const auto a = cool(m, 1.0, 1e30, taus, opts(method, 1e-10));
    const auto b = cool(m, 1.0, 1e20, taus, opts(method, 1e-10));
    CHECK(a.points.back().T == Approx(b.points.back().T).epsilon(1e-8));
    CHECK(a.points.back().R == Approx(b.points.back().R).epsilon(1e-8));
  }
  CHECK_THROWS_WITH(cool(m, 1.0, 1e50, taus, {}), Catch::Contains("R0 = 1e+50 is out of range: allowed [0, 1e30 T0]"));
}

TEST_CASE("cooling: log_spaced refuses more than 1e6 points by name (regression: --points 1e8 ran 31 s)") {
  CHECK(log_spaced(1.0, 2.0, 1'000'000).size() == 1'000'000);
  CHECK_THROWS_WITH(log_spaced(1.0, 2.0, 100'000'000), Catch::Contains("points = 100000000 is out of range"));
}

TEST_CASE("cooling: log_spaced holds the decades exactly (regression: grids printed 0.009999999999999995)") {
  const auto t = log_spaced(1e-3, 1e6, 61);  // the default grid of cool: 0.15 decades a step
  REQUIRE(t.size() == 61);
  CHECK(t[0] == 1e-3);
  CHECK(t[20] == 1.0);
  CHECK(t[40] == 1000.0);
  CHECK(t.back() == 1e6);
  for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i] / t[i - 1] == Approx(std::pow(10.0, 0.15)).epsilon(1e-14));
  const auto d = log_spaced(1e-4, 1e4, 9);
  for (int i = 0; i < 9; ++i) CHECK(d[static_cast<std::size_t>(i)] == std::stod("1e" + std::to_string(i - 4)));
}

TEST_CASE("cooling: collisions per particle along Eq. (18) against Haff's law and the conservative closed form") {
  // mu = 0: sqrt(T) = 1/(1 + g tau), g = (1 - eps^2)/8, so (3/4) int sqrt(T) = (3/4) ln(1 + g tau)/g.
  const double g = (1 - 0.81) / 8;
  for (double tau : {1e-3, 1.0, 1e3, 1e12}) {
    INFO("tau " << tau);
    CHECK(hcs_collisions_per_particle({0.9, 0.0, 0.5, -1, 0.4}, 1.0, 0.0, tau) ==
          Approx(0.75 * std::log1p(g * tau) / g).epsilon(1e-4));
  }
  // Conservative limit: u = sqrt(T) = u_inf coth(c u_inf tau + z0), so int u dtau = ln(sinh(z)/sinh(z0)) / c, with
  // ln sinh z = z + ln((1 - exp(-2z))/2) (sinh overflows at tau = 1e4).
  const auto log_sinh = [](double z) { return z + std::log(-std::expm1(-2 * z) / 2); };
  const ConservativeExact ex{0.4, 1.0, 0.0};
  const double c = 0.4 / (1.4 * 1.4);
  for (double tau : {0.5, 10.0, 1e4}) {
    INFO("tau " << tau);
    CHECK(hcs_collisions_per_particle({1.0, infinity, 1.0, -1, 0.4}, 1.0, 0.0, tau) ==
          Approx(0.75 * (log_sinh(ex.z(tau)) - log_sinh(ex.z(0))) / c).epsilon(1e-4));
  }
  // Friction cools nearly elastic spheres: far fewer collisions than Haff's law with eps = 0.999 alone.
  const double haff = 0.75 * std::log1p((1 - 0.999 * 0.999) / 8 * 1e9) / ((1 - 0.999 * 0.999) / 8);
  CHECK(hcs_collisions_per_particle({0.999, 0.5, 0.5, -1, 0.4}, 1.0, 0.0, 1e9) < 0.1 * haff);
}
