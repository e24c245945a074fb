// The tagged spinner (tagged_spinner.hpp): its collision integrals against Monte Carlo of the raw collision rule,
// against the closed forms of the two limits where the rule makes them elementary (mu = inf and a spin so large that
// every contact slides), and against the bulk's rate of Eq. (18) (averaged over a Maxwellian spin, the tagged
// sphere is the bulk); then the escape theory built on them. Monte Carlo comparisons are at 5 standard errors
// with fixed seeds, and each requires the standard error to be small against the value, so that it can fail.
#include "roughcool/theory/tagged_spinner.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <array>
#include <numbers>

#include "fixtures.hpp"
#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/random.hpp"

using namespace roughcool;
using roughcool::test::make;

namespace {

constexpr double pi = std::numbers::pi;

struct McSpin {
  double drift = 0, se_drift = 0, spread = 0, se_spread = 0;
};

// Sample the tagged sphere's partner and contact, apply the raw rule, average the spin change with the flux weight.
// Tagged sphere: v1 ~ N(0, T), omega1 = spin e_x; partner v2 ~ N(0, T), omega2 ~ N(0, R/I); normal uniform. A receding
// pair is the approaching pair of -n (the distribution of n is symmetric), so E[max(0,-g_n) X] = E[|g_n| X(n_app)]/2.
McSpin monte_carlo(const Material& m, double T, double R, double spin, int samples, std::uint64_t stream) {
  const CollisionRule rule(m);
  RandomStream rng(20001212, stream);
  const double I = m.q / 4.0, sv = std::sqrt(T), sw = std::sqrt(R / I);
  const auto gauss = [&](double sd) { return Vec3{sd * rng.normal(), sd * rng.normal(), sd * rng.normal()}; };
  double s1 = 0, s1q = 0, s2 = 0, s2q = 0;
  for (int i = 0; i < samples; ++i) {
    PairState p{gauss(sv), gauss(sv), spin * Vec3::UnitX(), gauss(sw)};
    Vec3 n = gauss(1.0).normalized();
    double gn = n.dot(p.v1 - p.v2);
    if (gn > 0) {
      n = -n;
      gn = -gn;
    }
    const Vec3 dw = rule.impulse(p, n, 1.0).dw;  // what apply() adds to omega1
    const double a = -0.5 * gn * dw.x(), b = -0.5 * gn * dw.squaredNorm();
    s1 += a;
    s1q += a * a;
    s2 += b;
    s2q += b * b;
  }
  const double c = 0.75 * std::sqrt(pi), n = samples;
  McSpin r;
  r.drift = c * s1 / n;
  r.se_drift = c * std::sqrt((s1q / n - (s1 / n) * (s1 / n)) / n);
  r.spread = c * s2 / n;
  r.se_spread = c * std::sqrt((s2q / n - (s2 / n) * (s2 / n)) / n);
  return r;
}

}  // namespace

TEST_CASE("tagged_spinner: drift and spread agree with Monte Carlo of the raw rule within 5 standard errors") {
  struct Case {
    Material m;
    double T, R, spin;
  };
  const Case cases[] = {
      {make(0.9, 0.5, 0.5), 1.0, 0.3, 0.5},          {make(0.9, 0.5, 0.5), 1.0, 0.3, 8.0},
      {make(0.9, 0.5, 0.5), 1.0, 0.3, 100.0},        {make(0.87, 0.25, 0.43), 0.01, 0.007, 0.3},
      {make(0.87, 0.25, 0.43), 1.0, 0.75, 3.0},      {make(0.6, 0.1, 0.8), 2.0, 4.0, 20.0},
      {make(0.9, 0.5, 0.5, -0.5), 1.0, 0.3, 30.0},   {make(0.9, infinity, 0.2), 1.0, 0.5, 4.0},
      {make(0.7, 3.0, -0.3, -1.0, 0.25), 1.0, 1.0, 2.0},
  };
  std::uint64_t stream = 0;
  for (const Case& c : cases) {
    const SpinRates q = tagged_spin_rates(c.m, c.T, c.R, c.spin);
    const McSpin mc = monte_carlo(c.m, c.T, c.R, c.spin, 400000, ++stream);
    INFO("eps " << c.m.eps << " mu " << c.m.mu << " beta0 " << c.m.beta0 << " beta_min " << c.m.beta_min << " T " << c.T
                << " R " << c.R << " spin " << c.spin << ": drift " << q.drift << " vs " << mc.drift << " +- "
                << mc.se_drift << ", spread " << q.spread << " vs " << mc.spread << " +- " << mc.se_spread);
    CHECK(std::abs(q.drift - mc.drift) <= 5 * mc.se_drift);
    CHECK(std::abs(q.spread - mc.spread) <= 5 * mc.se_spread);
    CHECK(mc.se_drift <= 0.03 * std::abs(q.drift));
    CHECK(mc.se_spread <= 0.01 * q.spread);
    CHECK(q.energy == Approx(2 * c.spin * q.drift + q.spread).epsilon(1e-14));
  }
}

TEST_CASE("tagged_spinner: mu = inf gives the elementary constant-beta integrals") {
  // eta = eta0 everywhere: E[eta0 g_t . b_hat] = eta0 |b| and E[|g_t|^2] = 2 sig2 + |b|^2 with sig2 = 2T + R/q, the
  // flux factor E[max(0, -g_n)] = sqrt(T/pi); over the orientation <sin^2> = 2/3. So
  //   drift = -eta0 s sqrt(T) / (2q),   spread = (3/q^2) eta0^2 sqrt(T) (2 sig2 + s^2/6).
  for (const double beta0 : {-0.7, 0.2, 1.0})
    for (const double s : {0.0, 0.7, 5.0, 300.0}) {
      const Material m = make(0.8, infinity, beta0);
      const double T = 0.3, R = 0.2, e0 = eta0(m), q = m.q, sig2 = 2 * T + R / q;
      const SpinRates r = tagged_spin_rates(m, T, R, s);
      INFO("beta0 " << beta0 << " s " << s);
      CHECK(r.drift == Approx(-e0 * s * std::sqrt(T) / (2 * q)).epsilon(1e-11).margin(1e-300));
      CHECK(r.spread == Approx(3 / (q * q) * e0 * e0 * std::sqrt(T) * (2 * sig2 + s * s / 6)).epsilon(1e-11));
    }
}

TEST_CASE("tagged_spinner: a very fast spinner always slides and loses spin at a rate independent of its spin") {
  // Every contact slides: Delta omega = -(mu (1+eps) |g_n| / q) omega_perp_hat. With g_n ~ N(0, 2T),
  // E[g_n^2; g_n < 0] = T and E[|g_n|^3; g_n < 0] = 4 T^{3/2}/sqrt(pi); the rate factor 3 sqrt(pi)/4 and the orientation
  // average of sin(theta) over sin(theta)/2 on [0, pi] (pi/4) give
  //   drift -> -3 pi^{3/2} mu (1+eps) T / (16 q),   spread -> 3 (mu (1+eps)/q)^2 T^{3/2};  corrections O((sigma/s)^2).
  for (const Material m : {make(0.9, 0.5, 0.5), make(0.87, 0.25, 0.43), make(0.5, 2.0, 0.9, -1.0, 0.25)}) {
    const double T = 2.0, R = 1.0, s = 1e5;
    const SpinRates r = tagged_spin_rates(m, T, R, s);
    const double f = m.mu * (1 + m.eps) / m.q;
    INFO("eps " << m.eps << " mu " << m.mu);
    CHECK(r.drift == Approx(-3 * std::pow(pi, 1.5) * f / 16 * T).epsilon(1e-7));
    CHECK(r.spread == Approx(3 * f * f * T * std::sqrt(T)).epsilon(1e-7));
    CHECK(large_spin_limit(m).offset == Approx(3 * std::pow(pi, 1.5) * f / 16).epsilon(1e-15));
    CHECK(large_spin_limit(m).slope == 0.0);
  }
  // With a floor the impulse scales with the spin again: eta -> eta_min.
  const Material fl = make(0.9, 0.5, 0.5, -0.5);
  const double s = 1e5, em = eta_min(fl), q = fl.q;
  const SpinRates r = tagged_spin_rates(fl, 1.0, 0.5, s);
  CHECK(r.drift / s == Approx(-em / (2 * q)).epsilon(1e-4));
  CHECK(r.spread / (s * s) == Approx(em * em / (2 * q * q)).epsilon(1e-4));
  CHECK(large_spin_limit(fl).slope == Approx(em / (2 * q)).epsilon(1e-15));
}

TEST_CASE("tagged_spinner: averaged over a Maxwellian spin the tagged sphere reproduces the bulk's dR/dtau of Eq. (18)") {
  // T_rot = I <|omega|^2> / 3 per sphere, so dR/dtau = (I/3) E_omega[d<|omega|^2>/dtau] over the bath's own spins:
  // an independent route, since hcs_reduced_rates is a closed form in the impact angle alone.
  for (const Material m : {make(0.9, 0.5, 0.5), make(0.87, 0.25, 0.43), make(0.6, 0.1, 0.8, -0.4), make(0.95, 1.0, -0.2),
                           make(0.9, infinity, 0.5)}) {
    for (const double R : {0.05, 0.8, 5.0}) {
      const double T = 1.0, I = m.q / 4, sw = std::sqrt(R / I);
      // Maxwell density of |omega| on [0, 12 sw]: 30-point Gauss-Legendre on each of three pieces.
      double avg = 0;
      for (int piece = 0; piece < 3; ++piece)
        avg += boost::math::quadrature::gauss<double, 30>::integrate(
            [&](double s) {
              const double p = std::sqrt(2 / pi) * s * s / (sw * sw * sw) * std::exp(-0.5 * s * s / (sw * sw));
              return p * tagged_spin_rates(m, T, R, s).energy;
            },
            4.0 * piece * sw, 4.0 * (piece + 1) * sw);
      const double dR = I / 3 * avg;
      const ReducedRateTerms t = hcs_reduced_rate_terms(m, R / (m.q * T));
      const double scale = std::abs(t.rot.production) + std::abs(t.rot.friction);
      INFO("eps " << m.eps << " mu " << m.mu << " R " << R << ": " << dR << " vs " << hcs_reduced_rates(m, R / m.q).rot);
      CHECK(std::abs(dR - hcs_reduced_rates(m, R / (m.q * T)).rot) <= 1e-8 * scale);
    }
  }
}

TEST_CASE("tagged_spinner: the spin rates scale as T and T^{3/2} with the bath") {
  const Material m = make(0.87, 0.25, 0.43);
  const SpinRates a = tagged_spin_rates(m, 1.0, 0.7, 3.0), b = tagged_spin_rates(m, 1e-6, 0.7e-6, 3e-3);
  CHECK(b.drift == Approx(1e-6 * a.drift).epsilon(1e-12));
  CHECK(b.spread == Approx(1e-9 * a.spread).epsilon(1e-12));
}

TEST_CASE("tail_theory: escape for finite mu without a floor, none for mu = inf, and no spin at mu = 0") {
  const TailTheory rough = tail_theory(make(0.9, 0.5, 0.5));  // the paper's Fig. 2 material
  REQUIRE(rough.escapes.has_value());
  CHECK(*rough.escapes);
  REQUIRE(rough.threshold.has_value());
  CHECK(*rough.threshold > 1.0);
  CHECK(rough.growth == Approx(-rough.a_T / 2).epsilon(1e-15));  // sliding: a fast spin is kept
  REQUIRE(rough.crossover_tau.has_value());
  CHECK(*rough.crossover_tau > rough.tau0);

  const TailTheory inf = tail_theory(make(0.9, infinity, 0.5));
  REQUIRE(inf.escapes.has_value());
  CHECK_FALSE(*inf.escapes);
  CHECK(inf.growth < 0);
  CHECK_FALSE(inf.threshold.has_value());
  CHECK_FALSE(inf.crossover_tau.has_value());

  const TailTheory smooth = tail_theory(make(0.9, 0.0, 0.5));
  CHECK_FALSE(smooth.escapes.has_value());
  CHECK(smooth.reason.find("mu = 0") != std::string::npos);
}

TEST_CASE("tail_theory: the threshold is where a spin's mean square neither gains nor loses on the bulk's") {
  // At the threshold u_c (units of sqrt(T)): |a_T| u^2 + d<|omega|^2>/dtau = 0, negative just below, positive above.
  const Material m = make(0.87, 0.25, 0.43);  // the paper's Fig. 8 material
  const TailTheory t = tail_theory(m);
  REQUIRE(t.threshold.has_value());
  const double uc = *t.threshold * t.rms_spin0 / std::sqrt(t.T0);
  const auto F = [&](double u) { return -t.a_T * u * u + tagged_spin_rates(m, 1.0, t.k, u).energy; };
  CHECK(F(0.999 * uc) < 0);
  CHECK(F(1.001 * uc) > 0);
  // k and a_T are the bulk's stationary state: R/T constant under Eq. (18).
  const ReducedRates r = hcs_reduced_rates(m, t.k / m.q);
  CHECK(r.rot / t.k == Approx(r.trans).epsilon(1e-8));
  CHECK(t.a_T == r.trans);
}

TEST_CASE("tail_theory: the spin a spinner keeps agrees with integrating its mean square through Haff cooling") {
  // Independent route: RK4 in l = int sqrt(T) dtau of d(s^2)/dl = T E(s/sqrt(T)), T = T0 e^{a_T l}, E the reduced
  // d<|omega|^2>/dtau at T = 1, up to l = 100/|a_T| (T = e^-100 T0: what is left to lose is below 1e-20 of s).
  const Material m = make(0.87, 0.25, 0.43);
  TailOptions o;
  o.spins = {6.0};
  const TailTheory t = tail_theory(m, o);
  REQUIRE(t.spinners.size() == 1);
  REQUIRE(t.spinners[0].final_spin.has_value());
  const double rms1 = t.rms_spin0 / std::sqrt(t.T0);  // bulk rms spin at T = 1
  const double aT = -t.a_T;
  double s2 = std::pow(6.0 * rms1, 2), l = 0;  // T0 = 1 units
  const auto rhs = [&](double ll, double y) {
    const double T = std::exp(-aT * ll), u = std::sqrt(y / T);
    return T * tagged_spin_rates(m, 1.0, t.k, u).energy;
  };
  const double h = 0.5 / aT;
  for (int i = 0; i < 200; ++i, l += h) {
    const double k1 = rhs(l, s2), k2 = rhs(l + h / 2, s2 + h / 2 * k1), k3 = rhs(l + h / 2, s2 + h / 2 * k2),
                 k4 = rhs(l + h, s2 + h * k3);
    s2 += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  CHECK(std::sqrt(s2) / rms1 == Approx(*t.spinners[0].final_spin).epsilon(2e-4));
}

TEST_CASE("tail_theory: a floor below which beta may not fall restores a spin-proportional impulse") {
  const TailTheory t = tail_theory(make(0.9, 0.5, 0.5, -0.5));
  REQUIRE(t.escapes.has_value());
  CHECK(t.growth == Approx(0.5 * (-t.a_T + t.limit.spread_slope - 2 * t.limit.slope)).epsilon(1e-15));
  CHECK_FALSE(*t.escapes);
}

namespace {

// Direct integration of one tagged spin through the bulk's cooling, in physical time: RK4 in ln tau of
// (ln T, ln R) under Eq. (18) (hcs_reduced_rates) and of ln <s^2> under d<s^2>/dtau = tagged_spin_rates(T, R, s),
// from the HCS state (tau0, T0, R0 = k T0) at 40 steps per decade. Neither the threshold nor the kept spin nor the
// crossover of tail_theory enters. `stop(tau, T, R, s2)` ends the run early (returns true).
struct DirectSpin {
  double tau = 0, T = 0, R = 0, s2 = 0;
};
template <class Stop>
DirectSpin integrate_spin(const Material& m, double tau0, double T0, double R0, double s0, double tau_end, Stop stop) {
  const auto rhs = [&](double x, const std::array<double, 3>& y) {
    const double tau = std::exp(x), T = std::exp(y[0]), R = std::exp(y[1]), s2 = std::exp(y[2]);
    const ReducedRates r = hcs_reduced_rates(m, R / (m.q * T));
    const double sT = std::sqrt(T);
    return std::array<double, 3>{tau * sT * r.trans, tau * sT * T * r.rot / R,
                                 tau * tagged_spin_rates(m, T, R, std::sqrt(s2)).energy / s2};
  };
  std::array<double, 3> y{std::log(T0), std::log(R0), 2 * std::log(s0)};
  double x = std::log(tau0);
  const int n = static_cast<int>(std::ceil(40 * std::log10(tau_end / tau0)));
  const double h = (std::log(tau_end) - x) / n;
  const auto add = [](const std::array<double, 3>& a, double c, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2]};
  };
  for (int i = 0; i < n; ++i) {
    const auto k1 = rhs(x, y), k2 = rhs(x + h / 2, add(y, h / 2, k1)), k3 = rhs(x + h / 2, add(y, h / 2, k2)),
               k4 = rhs(x + h, add(y, h, k3));
    for (int j = 0; j < 3; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    x += h;
    if (stop(std::exp(x), std::exp(y[0]), std::exp(y[1]), std::exp(y[2]))) break;
  }
  return {std::exp(x), std::exp(y[0]), std::exp(y[1]), std::exp(y[2])};
}

}  // namespace

TEST_CASE("rough_phase_escape: a point that escapes and one that does not, checked by direct integration") {
  // Two points of the beta0 = 0.5 phase line: eps = 0.6 (mu2 = 0.5) and mu = 0.6, 1.2 above it, each with a row at
  // mu = inf. A typical sample of 1e6 spheres at (0.6, 0.6) holds one escapee (N P = 1.39).
  const std::vector<FoldPoint> line{mu1_fold(0.6, 0.5, 0.4)};
  const auto pts = rough_phase_escape(line, {0.3, 0.6, 1.2}, 1e6);
  REQUIRE(pts.size() == 3);  // mu = 0.3 lies below mu2 = 0.5: not the rough phase
  CHECK(pts[0].mu == 0.6);
  CHECK(pts[1].mu == 1.2);
  CHECK(std::isinf(pts[2].mu));
  for (const EscapePoint& e : pts) CHECK(e.mu2 == Approx(0.5).epsilon(1e-15));  // Eq. (27) at eps = 0.6

  // mu = inf: constant beta, whose impulse grows with the spin. A spin 20 times the bulk's rms, followed directly,
  // falls back into the bulk within three decades of tau.
  const EscapePoint& cb = pts[2];
  REQUIRE(cb.tail.escapes.has_value());
  CHECK_FALSE(*cb.tail.escapes);
  CHECK_FALSE(cb.intermediate_asymptote());
  {
    const TailTheory& t = cb.tail;
    const Material m = make(0.6, infinity, 0.5);
    const DirectSpin d = integrate_spin(m, t.tau0, t.T0, t.k * t.T0, 20 * t.rms_spin0, 1e3 * t.tau0,
                                        [](double, double, double, double) { return false; });
    const double rms = std::sqrt(3 * d.R / (m.q / 4));
    CHECK(std::sqrt(d.s2) / rms < 1.5);
  }

  // mu = 0.6: escape. Spins 10 % above and below the threshold, followed directly for four decades of tau: the one
  // above gains on the bulk's rms spin by more than a factor 10 and levels off (it keeps a finite spin), the one
  // below ends within a factor 1.5 of the bulk's rms.
  const EscapePoint& ep = pts[0];
  REQUIRE(ep.tail.escapes.has_value());
  CHECK(*ep.tail.escapes);
  REQUIRE(ep.tail.threshold.has_value());
  const TailTheory& t = ep.tail;
  const Material m = make(0.6, 0.6, 0.5);
  const auto never = [](double, double, double, double) { return false; };
  const double I = m.q / 4;
  const DirectSpin above = integrate_spin(m, t.tau0, t.T0, t.k * t.T0, 1.1 * *t.threshold * t.rms_spin0,
                                          1e4 * t.tau0, never);
  const DirectSpin above_3 = integrate_spin(m, t.tau0, t.T0, t.k * t.T0, 1.1 * *t.threshold * t.rms_spin0,
                                            1e3 * t.tau0, never);
  const DirectSpin below = integrate_spin(m, t.tau0, t.T0, t.k * t.T0, 0.9 * *t.threshold * t.rms_spin0,
                                          1e4 * t.tau0, never);
  const auto rel = [&](const DirectSpin& d) { return std::sqrt(d.s2) / std::sqrt(3 * d.R / I); };
  CHECK(rel(above) > 10 * 1.1 * *t.threshold);
  CHECK(std::sqrt(above.s2 / above_3.s2) == Approx(1).epsilon(0.05));
  CHECK(rel(below) < 1.5);

  // The crossover of a typical sample of 1e6: its one escapee sits at the quantile 0.5/N of the Maxwell
  // distribution of |omega| at tau0; followed directly, its rotational energy (I/2) s^2 / N reaches the bulk's
  // (3/2) R at some tau. tail_theory's crossover_tau_N uses the spin kept for ever, below the spin on the way, so it
  // is an upper bound: the direct crossover lies below it, and within 5 % (the escapee is near its kept spin by
  // then).
  REQUIRE(ep.intermediate_asymptote());
  const double tx = *t.samples.front().crossover_tau;
  const boost::math::chi_squared chi3(3.0);
  const double sig_w = std::sqrt(t.k * t.T0 / I);
  const double s0 = sig_w * std::sqrt(boost::math::quantile(boost::math::complement(chi3, 0.5 / 1e6)));
  REQUIRE(s0 > *t.threshold * t.rms_spin0);
  // The crossover between two steps: linear interpolation of ln(escaped / bulk energy) in ln tau.
  double prev_x = std::log(t.tau0), prev_g = std::log(0.5 * I * s0 * s0 / 1e6 / (1.5 * t.k * t.T0)), x_cross = 0;
  integrate_spin(m, t.tau0, t.T0, t.k * t.T0, s0, 1e3 * tx, [&](double tau, double, double R, double s2) {
    const double x = std::log(tau), g = std::log(0.5 * I * s2 / 1e6 / (1.5 * R));
    if (g >= 0) x_cross = prev_x + (x - prev_x) * (-prev_g) / (g - prev_g);
    prev_x = x, prev_g = g;
    return g >= 0;
  });
  const double cross = std::exp(x_cross);
  INFO("direct crossover " << cross << ", tail_theory " << tx);
  CHECK(cross < 1.002 * tx);
  CHECK(cross > 0.95 * tx);
  // mu = 1.2: the tail escapes, but the threshold is far out and a typical sample of 1e6 holds no escapee.
  CHECK(*pts[1].tail.escapes);
  CHECK_FALSE(pts[1].intermediate_asymptote());
  CHECK(pts[1].tail.samples.front().expected_escapees < 0.5);
}

TEST_CASE("rough_phase_escape refuses a sample size or friction outside its range") {
  const std::vector<FoldPoint> line{mu1_fold(0.6, 0.5, 0.4)};
  CHECK_THROWS_WITH(rough_phase_escape(line, {0.6}, 0.5), Catch::Contains("N = 0.5"));
  CHECK_THROWS_WITH(rough_phase_escape(line, {infinity}, 1e6), Catch::Contains("mu"));
  CHECK_THROWS_WITH(rough_phase_escape(line, {-1.0}, 1e6), Catch::Contains("mu"));
}

TEST_CASE("tail_theory and tagged_spin_rates refuse bad input naming the parameter") {
  CHECK_THROWS_AS(tagged_spin_rates(make(0.9, 0.5, 0.5), 1.0, 0.3, -1.0), InvalidParameter);
  CHECK_THROWS_AS(tagged_spin_rates(make(0.9, 0.5, 0.5), 0.0, 0.3, 1.0), InvalidParameter);
  CHECK_THROWS_AS(tagged_spin_rates(make(1.5, 0.5, 0.5), 1.0, 0.3, 1.0), InvalidParameter);
  TailOptions o;
  o.sizes = {0.0};
  CHECK_THROWS_WITH(tail_theory(make(0.9, 0.5, 0.5), o), Catch::Contains("n = 0"));
  o.sizes = {};
  o.spins = {std::nan("")};
  CHECK_THROWS_WITH(tail_theory(make(0.9, 0.5, 0.5), o), Catch::Contains("spin"));
}

TEST_CASE("the provenance of an escape table records the grid, the sample size and how missing values are written") {
  Provenance p = Provenance::for_command("phase");
  set_escape_provenance(p, 1e7, 0.6, 3);
  const auto& f = p.fields();
  CHECK(f["N"] == 1e7);
  CHECK(f["mu_max"] == 0.6);
  CHECK(f["mu_points"] == 3);
  CHECK(f["escape_model"].get<std::string>().find("tagged sphere") != std::string::npos);
  CHECK(f["missing_value"].get<std::string>().find("threshold inf = no escape") != std::string::npos);
}
