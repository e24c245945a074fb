#include "roughcool/theory/cooling.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/small_mu.hpp"

namespace roughcool {

std::vector<double> log_spaced(double tau_min, double tau_max, int n) {
  if (!(tau_min > 0.0) || !std::isfinite(tau_min)) throw InvalidParameter("tau_min", "(0, tau_max)", tau_min);
  if (!(tau_max > tau_min) || !std::isfinite(tau_max)) throw InvalidParameter("tau_max", "(tau_min, inf)", tau_max);
  if (n < 2 || static_cast<std::size_t>(n) > max_output_times)
    throw InvalidParameter("points", "an integer in [2, 1000000]", n);
  std::vector<double> t(n);
  // In decades, with the step formed as (b - a) i / (n - 1): a grid from 1e-3 to 1e6 then holds 0.01, 1, 100 exactly,
  // not 0.009999999999999995 as exp(ln a + ...) gives.
  const double a = std::log10(tau_min), b = std::log10(tau_max);
  for (int i = 0; i < n; ++i) t[i] = std::pow(10.0, a + (b - a) * i / (n - 1));
  t.front() = tau_min;
  t.back() = tau_max;  // exact end points
  return t;
}

namespace {

bool produces_no_rotation(const Material& m) { return m.mu == 0.0 && m.beta_min == -1.0; }

// Integral of sqrt(T_Haff) over [0, tau_max]: the "number of collision times" that multiplies rate errors.
double haff_sqrtT_integral(double eps, double T0, double tau_max) {
  const double c = (1.0 - eps * eps) / 8.0;
  const double sq = std::sqrt(T0);
  if (c == 0.0) return sq * tau_max;
  return std::log1p(c * sq * tau_max) / c;
}

// log-spaced alpha grid including 0, for sup-bounds over the ratio.
std::vector<double> alpha_grid(double alpha_lo) {
  std::vector<double> g;
  if (alpha_lo <= 0.0) g.push_back(0.0);
  const double lo = std::max(alpha_lo, 1e-8);
  for (double a = lo; a < 1e14; a *= 1.25) g.push_back(a);
  return g;
}

struct Transform {
  double sigma;  // sqrt(T0): s = ln(1 + sigma tau)
  double s_of(double tau) const { return std::log1p(sigma * tau); }
  double dtau_ds(double s) const { return std::exp(s) / sigma; }
};

// Internal tolerances. X and Y are logarithms, so an absolute error in them is a relative error in T and R, and the
// local tolerance is an absolute one. Along the neutral direction of ln T the global error is close to the sum of the
// local errors, so each method's local tolerance sits a calibrated factor below the requested global accuracy; the
// factors are set from the measured global errors (tests/test_cooling.cpp checks global error <= rtol for every
// adaptive method against another method at 1e-14, over tau up to 1e8; gsl-rk8pd at factor 1 reached 1.2e-10 against
// rtol 1e-10 in the conservative limit to tau = 1e100 on one grid, 2e-12 at factor 1/2).
double local_tolerance_factor(OdeMethod m) {
  switch (m) {
    case OdeMethod::cvode_bdf: return 1.0 / 1000.0;
    case OdeMethod::cvode_adams: return 1.0 / 300.0;
    case OdeMethod::gsl_msbdf: return 1.0 / 3000.0;
    case OdeMethod::gsl_rk8pd: return 0.5;
    case OdeMethod::rk4: return 1.0;  // fixed step: tolerances unused
  }
  return 1.0;
}

}  // namespace

double min_rtol(OdeMethod method) {
  switch (method) {
    case OdeMethod::cvode_bdf: return 2e-11;
    case OdeMethod::cvode_adams: return 1e-12;
    case OdeMethod::gsl_msbdf: return 1e-11;
    case OdeMethod::gsl_rk8pd: return 1e-13;
    case OdeMethod::rk4: return 1e-15;
  }
  return 1e-15;
}

namespace {

OdeOptions ode_options(const CoolingOptions& o) {
  OdeOptions ode;
  ode.method = o.method;
  // floors: below them the solvers report "too much accuracy" for |ln T| ~ 30 (a few ulps)
  ode.atol = o.atol > 0.0 ? o.atol : std::max(o.rtol * local_tolerance_factor(o.method), 1e-15);
  ode.rtol = std::max(ode.atol * 1e-1, 1e-15);
  ode.fixed_step = o.rk4_step;
  ode.max_steps = o.max_steps;
  return ode;
}

void check_inputs(const Material& m, double T0, double R0, std::span<const double> tau_out, const CoolingOptions& o) {
  validate(m);
  if (!(T0 > 0.0) || !std::isfinite(T0)) throw InvalidParameter("T0", "(0, inf)", T0);
  if (!(R0 >= 0.0) || !std::isfinite(R0)) throw InvalidParameter("R0", "[0, inf)", R0);
  // R0 >> T0 heats T in a burst (T^{3/2} growth) shorter than the resolution of s = ln tau beyond this ratio.
  if (!(R0 <= max_initial_ratio * T0)) throw InvalidParameter("R0", "[0, 1e30 T0]", R0);
  if (tau_out.size() > max_output_times)
    throw InvalidParameter("tau.size()", "[0, 1000000] output times", static_cast<double>(tau_out.size()));
  const double floor = min_rtol(o.method);
  if (!(o.rtol >= floor && o.rtol <= 0.5))
    throw InvalidParameter("rtol",
                           fmt::format("[{:g}, 0.5] with method {}{}", floor, enum_name(o.method),
                                       o.method == OdeMethod::gsl_rk8pd || o.rtol > 0.5
                                           ? ""
                                           : fmt::format(" (gsl-rk8pd reaches {:g})", min_rtol(OdeMethod::gsl_rk8pd))),
                           o.rtol);
  if (!(o.atol >= 0.0 && o.atol < 1.0)) throw InvalidParameter("atol", "[0, 1) (0 = derived from rtol)", o.atol);
  for (std::size_t i = 0; i < tau_out.size(); ++i) {
    if (!(tau_out[i] >= 0.0) || !std::isfinite(tau_out[i])) throw InvalidParameter("tau", "finite values >= 0", tau_out[i]);
    if (i > 0 && !(tau_out[i] > tau_out[i - 1])) throw InvalidParameter("tau", "strictly increasing values", tau_out[i]);
  }
  // A fixed step too small to cross s = ln(sqrt(T0) tau) from the Taylor start (tau = 1e-7/sqrt(T0)) to the last
  // output within max_steps steps is refused up front, rather than failing after max_steps steps.
  if (o.method == OdeMethod::rk4 && !tau_out.empty() && tau_out.back() > 0.0) {
    const double span = std::max(std::log(std::sqrt(T0) * tau_out.back()) - std::log(1e-7), 1.0);
    const double min_step = span / static_cast<double>(o.max_steps);
    if (!(o.rk4_step >= min_step && std::isfinite(o.rk4_step)))
      throw InvalidParameter("rk4_step", fmt::format("[{:.3g}, inf) ({} steps at most over s in [ln 1e-7, {:.4g}])",
                                                     min_step, o.max_steps, span + std::log(1e-7)),
                             o.rk4_step);
  }
}

// T and R are computed as logarithms; a value a double cannot hold (T ~ 1e-600 at tau = 1e300 on Haff's law, or R
// below 1e-308 because T0 or mu is tiny) is refused rather than written as 0 or inf, naming the input to change.
constexpr double log_min = -708.0, log_max = 709.0;  // e^log_min and e^log_max: normal doubles with margin

bool representable(double log_value) { return log_value >= log_min && log_value <= log_max; }

std::string exp_text(double log_value) {
  return std::isfinite(log_value) ? fmt::format("exp({:.6g})", log_value)
         : log_value < 0          ? std::string("0 (below 1e-307)")
                                  : std::string("inf");
}

// Out of range at the Taylor start: the inputs make it so. The extreme one is named (with R0 = 0, R is made at a
// rate that vanishes with mu and q; T and R scale with T0). For R below the doubles with R(0) = 0 the smallest value
// that keeps R held follows from the refused one: the spin made is second order in mu (R ~ mu^2), and as hard
// spheres have no energy scale R = T0 r(sqrt(T0) tau) with r ~ tau early on, so R ~ T0^{3/2}.
[[noreturn]] void refuse_start(const Material& m, double T0, double R0, const char* quantity, double tau,
                               double log_value) {
  struct Input {
    const char* name;
    double value;
    double exponent;  // d ln R / d ln value at the start, 0 where no power law holds
  };
  const bool made_from_zero = R0 == 0.0 && quantity == std::string_view("R") && log_value < log_min;
  const Input culprit = T0 < 1e-100 || T0 > 1e100 ? Input{"T0", T0, T0 < 1.0 ? 1.5 : 0.0}
                        : m.mu < 1e-100           ? Input{"mu", m.mu, 2.0}
                        : m.q < 1e-100            ? Input{"q", m.q, 0.0}
                                                  : Input{"T0", T0, 1.5};
  const std::string here = fmt::format("(here {}(tau = {}) = {})", quantity, tau, exp_text(log_value));
  if (made_from_zero && culprit.exponent > 0.0 && std::isfinite(log_value)) {
    const double smallest = culprit.value * std::exp((log_min - log_value) / culprit.exponent);
    throw InvalidParameter(culprit.name,
                           fmt::format("[{:.3g}, inf) at these output times with R(0) = 0: below, R stays below "
                                       "1e-307, which a double can hold {}",
                                       smallest, here),
                           culprit.value);
  }
  throw InvalidParameter(culprit.name,
                         fmt::format("values for which {} stays within [1e-307, 1e307], which a double can hold {}",
                                     quantity, here),
                         culprit.value);
}

// Out of range at a later output time: the times are refused beyond the last one allowed. For T it is estimated
// from the value reached on Haff's law (T ~ tau^-2 in every phase: ln T falls by 2 per e-fold of tau); for R, whose
// decay law depends on the phase, it is the last output time that could be held, tau_held.
// Thrown by a right-hand side evaluated where T or R (given as its logarithm) has left the doubles.
struct LeftTheDoubles {
  const char* quantity;
  double tau, log_value;
};

[[noreturn]] void refuse_time(const char* quantity, double tau, double log_value, double tau_held) {
  const bool haff = quantity == std::string_view("T") && std::isfinite(log_value) && log_value < log_min;
  const std::string limit = haff ? fmt::format("about {:.3g}", std::max(tau_held, tau * std::exp(0.5 * (log_value - log_min))))
                                 : fmt::format("{:.6g}", tau_held);
  throw InvalidParameter("tau",
                         fmt::format("[0, {}]: beyond, {}(tau) leaves [1e-307, 1e307], which a double can hold "
                                     "({}(tau = {:.6g}) = {})",
                                     limit, quantity, quantity, tau, exp_text(log_value)),
                         tau);
}

// A point of the models whose T is Haff's law, refused where T or R (given as ln R, or R = 0) leaves the doubles.
void push_haff_point(CoolingResult& r, const Material& m, double T0, double tau, double log_R) {
  const double log_T = std::log(T0) - 2.0 * std::log1p((1.0 - m.eps * m.eps) * std::sqrt(T0) * tau / 8.0);
  const double tau_held = r.points.empty() ? 0.0 : r.points.back().tau;
  if (!representable(log_T)) refuse_time("T", tau, log_T, tau_held);
  const bool rotation = log_R > -std::numeric_limits<double>::infinity();
  if (rotation && !representable(log_R)) refuse_time("R", tau, log_R, tau_held);
  r.points.push_back({tau, haff_temperature(m.eps, T0, tau), rotation ? std::exp(log_R) : 0.0});
}

CoolingResult cool_smooth(const Material& m, double T0, double R0, std::span<const double> tau_out) {
  CoolingResult r;
  r.model = CoolingModel::smooth;
  for (double tau : tau_out) push_haff_point(r, m, T0, tau, std::log(R0));
  return r;
}

CoolingResult cool_small_mu(const Material& m, double T0, double R0, std::span<const double> tau_out,
                            const CoolingOptions& o) {
  CoolingResult r;
  r.model = CoolingModel::small_mu;
  if (R0 == 0.0) {  // Eq. (21) is linear in R: R = 0 stays 0
    for (double tau : tau_out) push_haff_point(r, m, T0, tau, std::log(0.0));
    return r;
  }
  // Y = ln R in s = ln(1 + sqrt(T0) tau); T from Eq. (20) exactly.
  const Transform tr{std::sqrt(T0)};
  const double K = small_mu_K(m), q = m.q, eps = m.eps;
  OdeProblem p;
  p.dim = 1;
  p.rhs = [&](double s, std::span<const double> y, std::span<double> dy) {
    const double tau = std::expm1(s) / tr.sigma;
    const double T = haff_temperature(eps, T0, tau);
    const double alpha = std::exp(y[0]) / (q * T);
    dy[0] = -tr.dtau_ds(s) * K * std::sqrt(T) / std::sqrt(1.0 + alpha);
  };
  std::vector<double> s_out;
  for (double tau : tau_out) s_out.push_back(tr.s_of(tau));
  const std::array<double, 1> y0{std::log(R0)};
  std::size_t i = 0;
  r.stats = integrate(p, 0.0, y0, s_out, ode_options(o), [&](double, std::span<const double> y) {
    push_haff_point(r, m, T0, tau_out[i++], y[0]);
  });
  return r;
}

// Conservative materials lose no energy in any collision: eps = 1 and beta = 1 at every impact angle (constant
// beta0 = 1, or a floor beta_min = 1). Their fixed point cools at exactly zero rate, which rounding of a_T would miss.
bool conserves_energy(const Material& m) {
  return m.eps == 1.0 && m.beta0 == 1.0 && (std::isinf(m.mu) || m.beta_min == 1.0);
}

// The state after the fixed point of the ratio is reached: Y = ln(R/T) stays at Y*, and with a* = a_T(alpha*)
// d(T^{-1/2})/dtau = -a*/2, so T(tau) = T_h / (1 - a* sqrt(T_h) (tau - tau_h)/2)^2 exactly (Haff's law).
struct FixedPointHandover {
  double tau = 0, X = 0, Y = 0, a_T = 0;
  double X_at(double t) const { return X - 2.0 * std::log1p(-a_T * std::exp(0.5 * X) * (t - tau) / 2.0); }
};

// Decides when the ratio has reached a stable fixed point to within the tolerance. In the collision clock
// sigma (d sigma = sqrt(T) d tau) the ratio obeys the autonomous dY/dsigma = G(Y) = a_R/k - a_T, k = e^Y, and
// dX/dsigma = a_T. Near a zero Y* of G with lambda = -G'(Y*) > 0, the offset d = Y - Y* decays like e^{-lambda sigma}
// monotonically, and all it still adds to X is a_T'(Y*) d / lambda. Both below 1 % of rtol: hand over. Without
// this, the relaxation rate lambda sqrt(T) tau in s = ln tau grows without bound where T barely cools (eps -> 1),
// which made the conservative limit stiff (13-16 s and a failure at tau = 1e10).
class FixedPointDetector {
 public:
  FixedPointDetector(const ReducedRateFunction& rates, const Material& m, double rtol)
      : rates_(rates), q_(m.q), tol_(0.01 * rtol), conservative_(conserves_energy(m)) {}

  std::optional<FixedPointHandover> check(double tau, double X, double Y) const {
    constexpr double h = 1e-5;
    double g0, a0, gp, ap, gm, am;
    if (!eval(Y, g0, a0) || !eval(Y + h, gp, ap) || !eval(Y - h, gm, am)) return std::nullopt;
    const double lambda = -(gp - gm) / (2.0 * h);
    if (!(lambda > 0.0)) return std::nullopt;
    const double d = g0 / lambda;  // Newton: Y* = Y + G(Y)/lambda
    const double dX = (ap - am) / (2.0 * h) * d / lambda;
    if (!(std::abs(d) <= tol_ && std::abs(dX) <= tol_)) return std::nullopt;
    FixedPointHandover f;
    f.tau = tau;
    f.X = X;
    f.Y = Y + d;
    double g, a;
    if (!eval(f.Y, g, a)) return std::nullopt;
    f.a_T = conservative_ ? 0.0 : a;
    return f;
  }

 private:
  bool eval(double Y, double& G, double& a_T) const {
    const double k = std::exp(Y);
    if (!(k > 0.0) || !std::isfinite(k / q_)) return false;
    const auto a = rates_(k / q_);
    G = a.rot / k - a.trans;
    a_T = a.trans;
    return std::isfinite(G);
  }
  const ReducedRateFunction& rates_;
  double q_, tol_;
  bool conservative_;
};

// The full model. Independent variable s = ln(sqrt(T0) tau), state X = ln T, Y = ln(R/T), started at
// tau_s = 1e-7/sqrt(T0) from a second-order Taylor series (remainder O((sqrt(T0) tau_s)^3) ~ 1e-21, relative).
// ln tau rather than ln(1 + tau): with R0 = 0, R/T grows like tau from 0, so Y = ln(R/T) behaves like ln tau near
// the start, which is linear in s = ln tau (and singular in ln(1 + tau), where a fixed-step method fails).
CoolingResult cool_full(const Material& m, double T0, double R0, std::span<const double> tau_out,
                        const CoolingOptions& o) {
  CoolingResult r;
  r.model = CoolingModel::full;
  const double sigma = std::sqrt(T0), q = m.q;
  const double tau_s = 1e-7 / sigma;
  const OdeOptions ode = ode_options(o);
  const ReducedRateFunction rates(m);
  const bool no_rotation = R0 == 0.0 && produces_no_rotation(m);
  r.rotation_identically_zero = no_rotation;
  // The spin made from R(0) = 0 is of order mu^2 (at beta_min = -1), which a double cannot hold below mu ~ 1e-154.
  if (R0 == 0.0 && m.beta_min == -1.0 && m.mu > 0.0 && m.mu < 1e-150)
    throw InvalidParameter("mu", "0 or [1e-150, inf) with R(0) = 0: the spin made grows like mu^2, which a double "
                                 "cannot hold below", m.mu);

  // tau-derivatives: dX/dtau = T^{1/2} a_T, dY/dtau = T^{1/2} (a_R / k - a_T), k = R/T = e^Y.
  auto dtau = [&](double X, double Y, double& dX, double& dY) {
    const double sqT = std::exp(0.5 * X);
    if (no_rotation) {
      dX = sqT * rates(0.0).trans;
      dY = 0.0;
      return;
    }
    const double k = std::exp(Y);
    if (!std::isfinite(k / q) || !std::isfinite(sqT)) {
      // A trial step far outside the solution (huge steps between sparse outputs can overshoot): NaN makes the
      // integrator reject the step and retry shorter instead of failing on alpha = inf.
      dX = dY = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    const auto a = rates(k / q);
    dX = sqT * a.trans;
    dY = sqT * (a.rot / k - a.trans);
  };

  // Taylor start. Without rotation: X(tau) = X0 + tau f + tau^2/2 (J f), with J f from a directional difference.
  // With rotation the expansion is in k = R/T, not in Y = ln k: for small R0 (down to 0) k grows from k0 by far
  // more than k0 within tau_s, so ln k is neither small-step nor smooth there, while k is (R0 = 1e-8 was 16 %
  // off at tau = 1e-7 as a Taylor series in Y). With F(k) = a_R - k a_T and G(k) = a_T at alpha = k/q:
  //   k' = sqrt(T) F, k'' = T F (G/2 + F'), X' = sqrt(T) G, X'' = T (G^2/2 + G' F), all at k0 = R0/T0.
  auto start = [&](double tau, double& X, double& Y) {
    const double X0 = std::log(T0);
    if (no_rotation) {
      double fX, fY, gX, gY;
      dtau(X0, 0.0, fX, fY);
      const double h = 1e-6 / std::max(1.0, std::abs(fX));
      dtau(X0 + h * fX, 0.0, gX, gY);
      X = X0 + tau * fX + 0.5 * tau * tau * (gX - fX) / h;
      Y = 0.0;
      return;
    }
    const double k0 = R0 / T0, hk = 1e-7 * std::max(1.0, k0);
    const auto a0 = rates(k0 / q), ah = rates((k0 + hk) / q);
    const double F0 = a0.rot - k0 * a0.trans, G0 = a0.trans;
    const double dF = ((ah.rot - (k0 + hk) * ah.trans) - F0) / hk, dG = (ah.trans - G0) / hk;
    const double k1 = sigma * F0, k2 = T0 * F0 * (0.5 * G0 + dF);
    const double X1 = sigma * G0, X2 = T0 * (0.5 * G0 * G0 + dG * F0);
    X = X0 + X1 * tau + 0.5 * X2 * tau * tau;
    Y = std::log(k0 + k1 * tau + 0.5 * k2 * tau * tau);
  };
  auto emit = [&](double tau, double X, double Y) {
    const auto refuse = [&](const char* quantity, double log_value) {
      // Before the Taylor start R = R0 + O(tau); with R0 = 0 an output time so early that R is still below the
      // doubles is the input to change (ln R grows like ln tau there).
      if (tau < tau_s && R0 == 0.0 && quantity == std::string_view("R") && log_value < log_min) {
        double Xs, Ys;
        start(tau_s, Xs, Ys);
        if (representable(Xs + Ys))
          throw InvalidParameter("tau_min",
                                 fmt::format("output times >= {:.3g}: with R(0) = 0, R(tau) grows from 0 like tau and is "
                                             "below 1e-307, which a double can hold, before (here R(tau = {}) = {})",
                                             tau_s * std::exp(log_min - (Xs + Ys)), tau, exp_text(log_value)),
                                 tau);
      }
      if (tau <= tau_s) refuse_start(m, T0, R0, quantity, tau, log_value);
      refuse_time(quantity, tau, log_value, r.points.empty() ? 0.0 : r.points.back().tau);
    };
    if (!representable(X)) refuse("T", X);
    if (!no_rotation && !representable(X + Y)) refuse("R", X + Y);
    r.points.push_back({tau, std::exp(X), no_rotation ? 0.0 : std::exp(X + Y)});
  };

  std::size_t first = 0;
  for (; first < tau_out.size() && tau_out[first] <= tau_s; ++first) {
    const double tau = tau_out[first];
    if (tau == 0.0) {
      r.points.push_back({0.0, T0, R0});
      continue;
    }
    double X, Y;
    start(tau, X, Y);
    emit(tau, X, Y);
  }
  if (first == tau_out.size()) return r;

  OdeProblem p;
  p.dim = no_rotation ? 1 : 2;
  p.rhs = [&](double s, std::span<const double> y, std::span<double> dy) {
    double dX, dY;
    dtau(y[0], no_rotation ? 0.0 : y[1], dX, dY);
    const double dtau_ds = std::exp(s) / sigma;  // tau = e^s / sigma
    dy[0] = dtau_ds * dX;
    if (!no_rotation) dy[1] = dtau_ds * dY;
    // A step that takes T or R beyond the doubles can make the rates overflow before an output time sees it:
    // that is the same refusal as at an output time, not a solver failure.
    if (!std::isfinite(dy[0]) || (!no_rotation && !std::isfinite(dy[1]))) {
      if (!representable(y[0])) throw LeftTheDoubles{"T", std::exp(s) / sigma, y[0]};
      if (!no_rotation && !representable(y[0] + y[1])) throw LeftTheDoubles{"R", std::exp(s) / sigma, y[0] + y[1]};
    }
  };
  // The integration grid: the outputs, plus check points at most one unit of s (a factor e in tau) apart, where the
  // solution may be handed over to the fixed-point solution (see below) even when the outputs are far apart.
  std::vector<double> s_grid, tau_grid;
  std::vector<bool> is_output;
  double s_prev = std::log(sigma * tau_s);
  for (std::size_t i = first; i < tau_out.size(); ++i) {
    const double s_i = std::log(sigma * tau_out[i]);
    const double gap = std::floor(s_i - s_prev);
    for (double k = 1; k < gap && !no_rotation; ++k) {
      s_grid.push_back(s_prev + k);
      tau_grid.push_back(std::exp(s_prev + k) / sigma);
      is_output.push_back(false);
    }
    s_grid.push_back(s_i);
    tau_grid.push_back(tau_out[i]);
    is_output.push_back(true);
    s_prev = s_i;
  }
  double X0, Y0;
  start(tau_s, X0, Y0);
  if (!representable(X0)) refuse_start(m, T0, R0, "T", tau_s, X0);
  if (!no_rotation && !representable(X0 + Y0)) refuse_start(m, T0, R0, "R", tau_s, X0 + Y0);
  const std::array<double, 2> y0{X0, Y0};
  std::size_t j = 0;  // grid index of the next observation
  std::size_t i = first;
  std::optional<FixedPointHandover> handover;
  const FixedPointDetector detector(rates, m, o.rtol);
  try {
  r.stats = integrate_until(
      p, std::log(sigma * tau_s), std::span<const double>(y0.data(), p.dim), s_grid, ode,
      [&](double, std::span<const double> y) {
        if (is_output[j]) emit(tau_out[i++], y[0], no_rotation ? 0.0 : y[1]);
      },
      [&](double, std::span<const double> y) {
        const double tau_j = tau_grid[j++];
        if (no_rotation || i == tau_out.size()) return false;
        handover = detector.check(tau_j, y[0], y[1]);
        return handover.has_value();
      });
  } catch (const LeftTheDoubles& e) {
    refuse_time(e.quantity, e.tau, e.log_value, r.points.empty() ? 0.0 : r.points.back().tau);
  }
  // The rest follows the fixed-point solution in closed form: no step is spent where nothing changes but ln T.
  for (; handover && i < tau_out.size(); ++i) {
    const double tau = tau_out[i];
    emit(tau, handover->X_at(tau), handover->Y);
  }
  r.fixed_point_from_tau = handover ? handover->tau : infinity;
  return r;
}

}  // namespace

double model_error_bound(CoolingModel model, const Material& m, double T0, double R0, double tau_max) {
  validate(m);
  if (model == CoolingModel::full) return 0.0;
  if (model == CoolingModel::automatic) throw InvalidParameter("model", "full, small-mu or smooth", "auto");
  // Both cheap models keep T on Haff's law, so the translational error is set by
  //   r_T = sup_alpha |a_T(alpha) - a_T^Haff| / |a_T^Haff|;
  // since d(T^{-1/2})/dtau = -a_T/2, a relative rate error <= r_T gives |T_model/T - 1| <= 2 r_T + r_T^2.
  const double haff = 0.25 * (1.0 - m.eps * m.eps);
  const bool no_rotation = produces_no_rotation(m);
  if (model == CoolingModel::smooth && no_rotation) return 0.0;  // exact
  if (R0 == 0.0 && !no_rotation) return infinity;                // both models keep R = 0, the full one does not
  const double alpha0 = R0 / (m.q * T0);
  double rT = 0.0, rR = 0.0;
  const double K = small_mu_K(m);
  const ReducedRateFunction rates(m);
  for (double alpha : alpha_grid(alpha0)) {
    const auto a = rates(alpha);
    rT = std::max(rT, std::abs(a.trans + haff));
    if (alpha > 0.0) {
      // d ln R / dtau = T^{1/2} a_R / (q alpha): compare with the model's 0 (smooth) or -K / sqrt(1+alpha) (small-mu).
      const double full = a.rot / (m.q * alpha);
      const double cheap = model == CoolingModel::smooth ? 0.0 : -K / std::sqrt(1.0 + alpha);
      rR = std::max(rR, std::abs(full - cheap));
    }
  }
  if (haff == 0.0) return rT == 0.0 && rR == 0.0 ? 0.0 : infinity;
  rT /= haff;
  const double T_bound = 2.0 * rT + rT * rT;
  // ln R drifts by at most rR * int T^{1/2} dtau (on the model's Haff T; the T error adds to it at first order).
  const double I = haff_sqrtT_integral(m.eps, T0, tau_max) * (1.0 + T_bound);
  const double R_bound = std::expm1(rR * I);
  return std::max(T_bound, R_bound);
}

CoolingResult cool(const Material& m, double T0, double R0, std::span<const double> tau_out,
                   const CoolingOptions& o) {
  check_inputs(m, T0, R0, tau_out, o);
  CoolingModel model = o.model;
  double bound = 0.0;
  const double tau_max = tau_out.empty() ? 0.0 : tau_out.back();
  if (model == CoolingModel::automatic) {
    model = CoolingModel::full;
    for (CoolingModel cheap : {CoolingModel::smooth, CoolingModel::small_mu}) {
      const double b = model_error_bound(cheap, m, T0, R0, tau_max);
      if (b <= o.rtol) {
        model = cheap;
        bound = b;
        break;
      }
    }
  } else {
    bound = model_error_bound(model, m, T0, R0, tau_max);
  }
  CoolingResult r;
  switch (model) {
    case CoolingModel::smooth: r = cool_smooth(m, T0, R0, tau_out); break;
    case CoolingModel::small_mu: r = cool_small_mu(m, T0, R0, tau_out, o); break;
    default: r = cool_full(m, T0, R0, tau_out, o); break;
  }
  r.model_error_bound = bound;
  if (R0 == 0.0 && produces_no_rotation(m)) r.rotation_identically_zero = true;
  for (const auto& pt : r.points)
    if (!std::isfinite(pt.T) || !std::isfinite(pt.R) || !(pt.T > 0.0) || pt.R < 0.0)
      throw SolverFailure("cooling: the integration produced a non-finite or negative temperature");
  return r;
}

double hcs_collisions_per_particle(const Material& m, double T0, double R0, double tau) {
  validate(m);
  if (!(T0 > 0.0 && std::isfinite(T0))) throw InvalidParameter("T0", "(0, inf)", T0);
  if (!(tau >= 0.0 && std::isfinite(tau))) throw InvalidParameter("tau", "[0, inf)", tau);
  const double u0 = std::sqrt(T0), tau0 = std::min(tau, 1e-6 / u0);
  double integral = u0 * tau0;  // sqrt(T) stays sqrt(T0) to O(tau0) before the first point
  if (tau > tau0) {
    // Simpson's rule in ln tau, 20 points per decade: at late times sqrt(T) tau is nearly constant in ln tau.
    const int intervals = 2 * (1 + static_cast<int>(10.0 * std::log10(tau / tau0)));
    const auto taus = log_spaced(tau0, tau, intervals + 1);
    CoolingOptions o;
    o.rtol = 1e-6;
    try {
      const auto r = cool(m, T0, R0, taus, o);
      const double h = std::log(tau / tau0) / intervals;
      const auto f = [&](std::size_t i) { return std::sqrt(r.points[i].T) * r.points[i].tau; };
      double sum = f(0) + f(r.points.size() - 1);
      for (std::size_t i = 1; i + 1 < r.points.size(); ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(i);
      integral += h / 3.0 * sum;
    } catch (const InvalidParameter&) {
      // Haff's law: sqrt(T) = sqrt(T0) / (1 + g sqrt(T0) tau), g = (1 - eps^2)/8.
      const double g = (1.0 - m.eps * m.eps) / 8.0;
      integral = g * u0 * tau < 1e-8 ? u0 * tau : std::log1p(g * u0 * tau) / g;
    }
  }
  return 0.75 * integral;
}

Provenance cooling_provenance(const Material& m, double T0, double R0, const CoolingOptions& o,
                              const CoolingResult& r) {
  Provenance meta = Provenance::for_command("cool");
  meta.material(m)
      .set("T0", T0)
      .set("R0", R0)
      .set("model_requested", std::string(enum_name(o.model)))
      .set("model", std::string(enum_name(r.model)))
      .set("model_error_bound", json_number(r.model_error_bound))
      .set("method", r.model == CoolingModel::smooth ? "exact" : std::string(enum_name(o.method)))
      .set("rtol", o.rtol)
      .set("atol_log_variables", o.atol)
      .set("variables", r.model == CoolingModel::full
                            ? "s = ln(sqrt(T0) tau), X = ln T, Y = ln(R/T); Taylor start at tau = 1e-7/sqrt(T0)"
                            : "s = ln(1 + sqrt(T0) tau), Y = ln R; T exact (Haff)")
      .set("steps", r.stats.steps)
      .set("rhs_evals", r.stats.rhs_evals)
      .set("phi_reading", cooling_packing_fraction_note);
  if (o.method == OdeMethod::rk4) meta.set("rk4_step", o.rk4_step);
  return meta;
}

}  // namespace roughcool
