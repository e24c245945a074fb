#include "roughcool/theory/tagged_spinner.hpp"

#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/interpolators/cardinal_cubic_b_spline.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_rates.hpp"

namespace roughcool {

namespace {

constexpr double pi = std::numbers::pi;

// Gauss-Legendre nodes and weights on [-1, 1] (GSL's tables, computed once).
struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(std::size_t n) {
    gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(n);
    x.resize(n);
    w.resize(n);
    for (std::size_t i = 0; i < n; ++i) gsl_integration_glfixed_point(-1.0, 1.0, i, &x[i], &w[i], t);
    gsl_integration_glfixed_table_free(t);
  }
  // Sum of w f over [a, b].
  template <class F>
  void add(double a, double b, F&& f) const {
    if (!(b > a)) return;
    const double h = 0.5 * (b - a), c = 0.5 * (b + a);
    for (std::size_t i = 0; i < x.size(); ++i) f(c + h * x[i], h * w[i]);
  }
};
const GaussLegendre& gl_x() {
  static const GaussLegendre g(32);
  return g;
}
const GaussLegendre& gl_r() {
  static const GaussLegendre g(64);
  return g;
}
const GaussLegendre& gl_theta() {
  static const GaussLegendre g(40);
  return g;
}

// |g_n| ~ half-normal of variance 2 (T = 1) with the flux weight |g_n|: psi(x) = x exp(-x^2/4) / sqrt(4 pi).
// e^-40 is below double rounding of the moments.
constexpr double x_max = 12.649110640673518;  // 2 sqrt(40)

// X1 = int psi eta dx, X2 = int psi eta^2 dx at tangential speed r: the rule's eta (CollisionRule::eta), split where it
// has kinks (x = r c: sliding/sticking, Eq. (6); x = r c_min: the floor).
struct XMoments {
  double m1 = 0, m2 = 0;
};
XMoments x_moments(const CollisionRule& rule, double r, double c, double c_min) {
  XMoments out;
  const auto f = [&](double x, double w) {
    const double e = rule.eta(x, r);
    const double p = w * x * std::exp(-0.25 * x * x);
    out.m1 += p * e;
    out.m2 += p * e * e;
  };
  const double b1 = std::min(r * c_min, x_max), b2 = std::min(r * c, x_max);
  gl_x().add(0.0, b1, f);
  gl_x().add(b1, b2, f);
  gl_x().add(b2, x_max, f);
  const double norm = 1.0 / std::sqrt(4.0 * pi);
  out.m1 *= norm;
  out.m2 *= norm;
  return out;
}

}  // namespace

namespace detail {

SpinRates tagged_spin_rates_reduced(const Material& m, double k, double s) {
  const CollisionRule rule(m);
  const double q = m.q;
  const double c = abs_cot_gamma0(m);  // 0 for mu = inf, inf for mu = 0
  // Below |g_n|/|g_t| = c_min the sliding eta is under the floor eta_min.
  const double c_min = std::isinf(m.mu) ? 0.0 : (m.mu > 0 ? 2.0 * eta_min(m) / ((1.0 + m.eps) * m.mu) : infinity);
  // g_t = b + xi: b = (1/2) n x omega (|b| = s sin(theta)/2), xi = v12_t + (1/2) n x omega2 ~ 2D normal of variance
  // sig2 = 2 + k/q per component (T = 1; (1/2) n x omega2 has variance R/(4I) = R/q).
  const double sig2 = 2.0 + k / q, sig = std::sqrt(sig2);
  // J1 = E[|g_n| eta g_t . b_hat], J2 = E[|g_n| eta^2 |g_t|^2] over g_n < 0 and xi, at |b| = b. The angle of g_t about
  // b integrates to the Bessel functions I1, I0 (a Rice distribution of |g_t| = r).
  const auto J = [&](double b) {
    double j1 = 0, j2 = 0;
    const double lo = std::max(0.0, b - 10.0 * sig), hi = b + 10.0 * sig;
    const auto f = [&](double r, double w) {
      const double z = r * b / sig2;
      const double g = w * (r / sig2) * std::exp(-0.5 * (r - b) * (r - b) / sig2);
      if (!(g > 0)) return;
      const XMoments xm = x_moments(rule, r, c, c_min);
      j1 += g * gsl_sf_bessel_I1_scaled(z) * r * xm.m1;
      j2 += g * gsl_sf_bessel_I0_scaled(z) * r * r * xm.m2;
    };
    if (lo > 0) {
      gl_r().add(lo, b, f);
      gl_r().add(b, hi, f);
    } else {
      gl_r().add(0.0, hi, f);
    }
    return std::pair{j1, j2};
  };
  // Orientation of omega against n: density sin(theta)/2 on [0, pi], symmetric about pi/2. For a large spin the
  // contacts with sin(theta) < sig/s are the only ones not dominated by it: a separate piece there.
  double d1 = 0, d2 = 0;
  const auto g = [&](double th, double w) {
    const double st = std::sin(th);
    const auto [j1, j2] = J(0.5 * s * st);
    d1 += w * st * st * j1;  // sin(theta): omega_perp_hat . omega_hat
    d2 += w * st * j2;
  };
  const double th1 = s > 20.0 * sig ? std::asin(20.0 * sig / s) : 0.5 * pi;
  gl_theta().add(0.0, th1, g);
  gl_theta().add(th1, 0.5 * pi, g);
  // d<Delta omega>/dtau = -(2/q) rate E[|g_n| eta g_t.b_hat] omega_perp_hat; rate = 3 sqrt(pi)/4 (flux-weighted).
  // With the two halves of theta: int_0^pi (sin/2) sin J1 = int_0^{pi/2} sin^2 J1, int_0^pi (sin/2) J2 = int_0^{pi/2} sin J2.
  const double rate = 0.75 * std::sqrt(pi);
  SpinRates out;
  out.drift = -rate * (2.0 / q) * d1;
  out.spread = rate * (4.0 / (q * q)) * d2;
  out.energy = 2.0 * s * out.drift + out.spread;
  return out;
}

}  // namespace detail

SpinRates tagged_spin_rates(const Material& m, double T, double R, double spin) {
  validate(m);
  validate_state(T, R);
  if (!(spin >= 0.0 && spin <= 1e150)) throw InvalidParameter("spin", "[0, 1e150]", spin);
  // Homogeneity: g scales with sqrt(T), eta depends on |g_n|/|g_t| only, so drift ~ T, spread ~ T^{3/2}.
  const double rt = std::sqrt(T);
  const SpinRates r = detail::tagged_spin_rates_reduced(m, R / T, spin / rt);
  SpinRates out;
  out.drift = T * r.drift;
  out.spread = T * rt * r.spread;
  out.energy = 2.0 * spin * out.drift + out.spread;
  return out;
}

LargeSpinLimit large_spin_limit(const Material& m) {
  validate(m);
  LargeSpinLimit l;
  const double q = m.q;
  // Every contact of a fast spinner slides: |Delta omega| = mu (1+eps) |g_n| / q along -omega_perp, whatever the spin;
  // E[|g_n|^2; g_n < 0] = 1 and int_0^pi (sin/2) sin^2... = pi/4 give the offset. With mu = inf or a floor the impulse is
  // eta_x g_t, proportional to the spin: Delta omega = -(eta_x/q) omega_perp, <sin^2> = 2/3.
  double eta_x = -1;
  if (std::isinf(m.mu))
    eta_x = eta0(m);
  else if (m.beta_min > -1.0)
    eta_x = eta_min(m);
  if (eta_x >= 0) {
    l.slope = eta_x / (2.0 * q);
    l.spread_slope = eta_x * eta_x / (2.0 * q * q);
  } else {
    l.offset = 3.0 * std::pow(pi, 1.5) * m.mu * (1.0 + m.eps) / (16.0 * q);
  }
  return l;
}

namespace {

// Share of a Maxwellian spin (|omega| with per-component standard deviation sig_w) above u: chi with 3 dof.
double maxwell_tail(double u, double sig_w) {
  const double z = u / sig_w;
  return std::erfc(z / std::numbers::sqrt2) + std::sqrt(2.0 / pi) * z * std::exp(-0.5 * z * z);
}

struct Escape {
  double u_c = 0, kappa = 0, a_off = 0, U = 0;
  double w_lo = 0, w_hi = 0, h_lo = 0;
  std::vector<double> w, icum;  // fine grid of w = ln(u - u_c) and int_w^{w_hi} dw'/h
  // ln C(u0): u(l) -> C e^{kappa l} for a spinner started at u0 (T0 = 1).
  double ln_C(double u0) const {
    const double w0 = std::log(u0 - u_c);
    double I;
    if (w0 <= w_lo) {
      I = icum.front() + (w_lo - w0) / h_lo;
    } else {
      const double pos = (w0 - w_lo) / (w_hi - w_lo) * static_cast<double>(w.size() - 1);
      const std::size_t i = std::min(static_cast<std::size_t>(pos), w.size() - 2);
      const double f = pos - static_cast<double>(i);
      I = (1 - f) * icum[i] + f * icum[i + 1];
    }
    return std::log(U - a_off / kappa) - kappa * I;
  }
};

}  // namespace

TailTheory tail_theory(const Material& m, const TailOptions& opt) {
  validate(m);
  for (double n : opt.sizes)
    if (!(n >= 1.0 && n <= 1e15)) throw InvalidParameter("n", "[1, 1e15] (sample size)", n);
  for (double s : opt.spins)
    if (!(s >= 0.0 && s <= 1e6)) throw InvalidParameter("spin", "[0, 1e6] (units of the bulk rms spin)", s);
  TailTheory t;
  t.limit = large_spin_limit(m);
  if (m.mu == 0.0 && m.beta_min == -1.0) {
    t.reason = "mu = 0 without a floor: collisions exert no torque, so no sphere ever spins (R stays 0)";
    t.crossover_reason = t.reason;
    return t;
  }
  // The HCS the theory reaches from T = 1, R = 0.
  const std::vector<double> taus = log_spaced(1e-3, 1e12, 301);
  const CoolingResult cr = [&] {
    try {
      return cool(m, 1.0, 0.0, taus, CoolingOptions{});
    } catch (const InvalidParameter& e) {
      if (e.name() != "mu") throw;
      // Said in the tail's terms: the user gave no R(0).
      throw InvalidParameter("mu", "0 or [1e-150, inf): the bulk's cooling state, reached from R = 0, makes spin at a "
                                   "rate of order mu^2, which a double cannot hold below",
                             m.mu);
    }
  }();
  const CoolingPoint& last = cr.points.back();
  const double ratio_end = last.R / last.T;
  // The stationary ratio: where the integration handed over to the fixed point, or (slow algebraic approach near the
  // fold of the intermediate phase) the stable zero of Eq. (23) that R/T has come within 1 % of.
  std::optional<double> k;
  if (std::isfinite(cr.fixed_point_from_tau)) {
    k = ratio_end;
  } else if (m.beta_min == -1.0) {
    for (const FixedPoint& z : asymptotic_state(m).zeros)
      if (z.stability == Stability::stable && std::abs(ratio_end - z.k) <= 0.01 * z.k) k = z.k;
  }
  if (!k) {
    t.reason = "the bulk reaches no stationary R/T by tau = 1e12 (its own rotation outlasts translation): "
               "no bulk for a spinner to escape from";
    t.crossover_reason = t.reason;
    return t;
  }
  t.k = *k;
  for (const CoolingPoint& p : cr.points)
    if (std::abs(p.R / p.T - t.k) <= 0.01 * t.k) {
      t.tau0 = p.tau;
      t.T0 = p.T;
      break;
    }
  const double q = m.q, I = q / 4.0;
  t.a_T = hcs_reduced_rates(m, t.k / q).trans;
  const double sig_w = std::sqrt(t.k / I), rms = std::sqrt(3.0) * sig_w;  // at T = 1
  t.rms_spin0 = rms * std::sqrt(t.T0);
  if (!(t.a_T < -1e-12)) {  // rounding of a rate that vanishes (eps = 1 with beta = 1 or -1)
    t.reason = "the bulk does not cool (a_T = 0): there is no Haff decay to outlast";
    t.crossover_reason = t.reason;
    return t;
  }
  const double aT = -t.a_T;
  // Reduced time l = int sqrt(T) dtau, u = s / sqrt(T): d(u^2)/dl = F(u) = |a_T| u^2 + d<|omega|^2>/dtau at T = 1.
  const auto F = [&](double u) {
    ++t.quadratures;
    return aT * u * u + detail::tagged_spin_rates_reduced(m, t.k, u).energy;
  };
  t.growth = 0.5 * (aT + t.limit.spread_slope - 2.0 * t.limit.slope);
  if (!(t.growth > 0.0)) {
    t.escapes = false;
    t.reason = "the tangential impulse of a fast spinner grows with its spin: it decays faster than the bulk's rms";
    t.crossover_reason = "no sphere escapes";
    return t;
  }
  const double kappa = t.growth;
  const double U = 1e3 * std::max({rms, t.limit.offset / kappa});
  // The largest zero of F: scan down from U, refine by TOMS 748.
  const int n_scan = 48;
  double hi = U, f_hi = F(U), lo = 0, f_lo = 0;
  bool found = false;
  for (int i = 1; i <= n_scan; ++i) {
    lo = U * std::pow(0.1 * rms / U, static_cast<double>(i) / n_scan);
    f_lo = F(lo);
    if (f_lo <= 0.0 && f_hi > 0.0) {
      found = true;
      break;
    }
    hi = lo;
    f_hi = f_lo;
  }
  if (!found) {
    t.escapes = std::nullopt;
    t.reason = f_hi > 0.0 ? "d<|omega|^2>/dl is positive at every spin scanned: no stable bulk spin"
                          : "no threshold below 1e3 times the larger of the bulk rms spin and offset/growth";
    t.crossover_reason = t.reason;
    return t;
  }
  std::uintmax_t iters = 100;
  const auto br = boost::math::tools::toms748_solve(F, lo, hi, f_lo, f_hi,
                                                    boost::math::tools::eps_tolerance<double>(40), iters);
  Escape e;
  e.u_c = 0.5 * (br.first + br.second);
  e.kappa = kappa;
  e.U = U;
  t.escapes = true;
  t.threshold = e.u_c / rms;
  t.escape_fraction = maxwell_tail(e.u_c, sig_w);
  // du/dl = G(u) = F/(2u) = (u - u_c) h(u): h tabulated on w = ln(u - u_c), uniform, and splined.
  e.w_lo = std::log(1e-4 * e.u_c);
  e.w_hi = std::log(U - e.u_c);
  const int n_tab = 65;
  const double dw = (e.w_hi - e.w_lo) / (n_tab - 1);
  std::vector<double> h(n_tab);
  for (int i = 0; i < n_tab; ++i) {
    const double u = e.u_c + std::exp(e.w_lo + i * dw);
    h[i] = F(u) / (2.0 * u) / (u - e.u_c);
  }
  e.h_lo = h.front();
  e.a_off = kappa * U - h.back() * (U - e.u_c);  // tail model: G = kappa u - a_off beyond U
  boost::math::interpolators::cardinal_cubic_b_spline<double> spline(h.begin(), h.end(), e.w_lo, dw);
  const std::size_t n_fine = 4001;
  e.w.resize(n_fine);
  e.icum.assign(n_fine, 0.0);
  const double dwf = (e.w_hi - e.w_lo) / (n_fine - 1);
  for (std::size_t i = 0; i < n_fine; ++i) e.w[i] = e.w_lo + i * dwf;
  for (std::size_t i = n_fine - 1; i-- > 0;)
    e.icum[i] = e.icum[i + 1] + 0.5 * dwf * (1.0 / spline(e.w[i]) + 1.0 / spline(e.w[i + 1]));
  const bool keeps = t.limit.slope == 0.0;  // a finite spin is kept for ever (otherwise a slower power-law decay)
  // Escaped energy over the bulk's, both at T(l): e^{2 kappa l} M with M = E[(I/2) C^2; u0 > u_c] / ((3/2) k).
  const auto energy_of = [&](double u0) { return 0.5 * I * std::exp(2.0 * e.ln_C(u0)) / (1.5 * t.k); };
  double M = 0;
  {
    const double wa = e.w_lo - 20.0, wb = std::log(std::sqrt(e.u_c * e.u_c + 120.0 * sig_w * sig_w) - e.u_c);
    const int n = 4000;
    const double d = (wb - wa) / n;
    const auto density = [&](double u) {  // Maxwell density of |omega|
      return std::sqrt(2.0 / pi) * u * u / (sig_w * sig_w * sig_w) * std::exp(-0.5 * u * u / (sig_w * sig_w));
    };
    for (int i = 0; i <= n; ++i) {
      const double w = wa + i * d, u = e.u_c + std::exp(w);
      M += (i == 0 || i == n ? 0.5 : 1.0) * d * density(u) * (u - e.u_c) * energy_of(u);
    }
  }
  if (keeps) t.energy_share0 = M;
  const auto crossover = [&](double share) -> std::optional<double> {
    if (!(share > 0.0)) return std::nullopt;
    const double l_x = share >= 1.0 ? 0.0 : std::log(1.0 / share) / (2.0 * kappa);
    return t.tau0 + 2.0 / (aT * std::sqrt(t.T0)) * std::expm1(0.5 * aT * l_x);
  };
  t.crossover_tau = crossover(M);
  if (!t.crossover_tau) t.crossover_reason = "the escaped share underflows a double";
  const boost::math::chi_squared chi3(3.0);
  for (double N : opt.sizes) {
    SampleCrossover sc;
    sc.size = N;
    sc.expected_escapees = N * t.escape_fraction;
    sc.p_any = -std::expm1(-sc.expected_escapees);
    const double J = std::floor(sc.expected_escapees + 0.5);
    if (J < 1.0) {
      sc.reason = "a typical sample of this size has no sphere above the threshold";
    } else if (J > 20000.0) {
      sc.crossover_tau = t.crossover_tau;  // self-averaging: the infinite-sample share
    } else {
      double share = 0;
      for (double j = 1; j <= J; ++j) {
        const double p = (j - 0.5) / N;
        const double u = sig_w * std::sqrt(boost::math::quantile(boost::math::complement(chi3, p)));
        if (u > e.u_c) share += energy_of(u);
      }
      sc.crossover_tau = crossover(share / N);
      if (!sc.crossover_tau) sc.reason = "the escaped share underflows a double";
    }
    t.samples.push_back(sc);
  }
  for (double s : opt.spins) {
    SpinnerAsymptote a;
    a.spin = s;
    const double u0 = s * rms;
    if (!(u0 > e.u_c)) {
      a.reason = "below the threshold: it stays with the bulk";
    } else if (keeps) {
      a.final_spin = std::exp(e.ln_C(u0)) / rms;
    } else {
      a.reason = fmt::format("decays as tau^-{:.4g}, slower than the bulk's rms spin (tau^-1)", 1.0 - 2.0 * kappa / aT);
    }
    t.spinners.push_back(a);
  }
  return t;
}

namespace {
// The (point, mu) pairs of rough_phase_escape, in its output order, tail still to compute.
std::vector<EscapePoint> escape_points_to_compute(const std::vector<FoldPoint>& line, const std::vector<double>& mu) {
  std::vector<EscapePoint> out;
  for (const FoldPoint& p : line) {
    std::vector<double> here;
    for (double x : mu)
      if (x > p.mu2) here.push_back(x);
    here.push_back(infinity);
    for (double x : here) {
      EscapePoint e;
      e.eps = p.eps, e.beta0 = p.beta0, e.q = p.q, e.mu1 = p.mu1, e.mu2 = p.mu2, e.mu = x;
      out.push_back(std::move(e));
    }
  }
  return out;
}
}  // namespace

std::size_t rough_phase_escape_points(const std::vector<FoldPoint>& line, const std::vector<double>& mu) {
  return escape_points_to_compute(line, mu).size();
}

std::vector<EscapePoint> rough_phase_escape(const std::vector<FoldPoint>& line, const std::vector<double>& mu,
                                            double size, unsigned threads) {
  if (!(size >= 1.0 && size <= 1e15)) throw InvalidParameter("N", "[1, 1e15] (sample size)", size);
  for (double x : mu)
    if (!(x > 0.0 && x < infinity)) throw InvalidParameter("mu", "(0, inf) (friction values of the rough phase)", x);
  TailOptions opt;
  opt.sizes = {size};
  std::vector<EscapePoint> out = escape_points_to_compute(line, mu);
  // Each point is independent and tail_theory keeps no shared state: the threads take the next point in turn and
  // the first error (in output order) is rethrown after all have stopped.
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(out.size());
  auto work = [&] {
    for (std::size_t i; (i = next++) < out.size();) {
      try {
        Material m;
        m.eps = out[i].eps, m.beta0 = out[i].beta0, m.q = out[i].q, m.mu = out[i].mu;
        out[i].tail = tail_theory(m, opt);
      } catch (...) {
        errors[i] = std::current_exception();
        next = out.size();
      }
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(threads ? threads : std::thread::hardware_concurrency(),
                                                     static_cast<unsigned>(std::max<std::size_t>(out.size(), 1))));
  {
    std::vector<std::jthread> pool;
    for (unsigned k = 1; k < n; ++k) pool.emplace_back(work);
    work();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

void set_escape_provenance(Provenance& p, double size, double mu_max, int mu_points) {
  p.set("N", size).set("mu_max", mu_max).set("mu_points", mu_points)
      .set("escape_model", "one tagged sphere in a Gaussian HCS bath, Walton rule, no floor (docs/tail.md); "
                           "escapes: a spin above the threshold grows against the bulk's for ever")
      .set("escape_method", "roughcool tail at each point: threshold by TOMS 748, crossover from the typical "
                            "order statistics of a sample of N (crossover_tau_N) and of an infinite sample")
      .set("missing_value", "escapes -1 = undefined (the bulk does not cool); threshold inf = no escape; "
                            "crossover_tau inf = no crossover (no escapee in a typical sample of N, or no escape); "
                            "intermediate_asymptote 1 = a typical sample of N overtakes its bulk at crossover_tau_N");
}

}  // namespace roughcool
