// Eq. (23), its zeros and their stability. The argument that no zero is missed is in docs/phase.md:
// with F(y) = (1 + y^2) f and y = c x, F'(y)/y is strictly decreasing, so F has one maximum and f at most
// two zeros; the code follows the argument branch by branch.
#include "roughcool/theory/asymptotic.hpp"

// Brackets expand by 16 at most 248 times from alpha = 1 (16^249 < 1e300), so alpha stays finite.

#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <numbers>

#include "roughcool/theory/detail/asymptotic_series.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/collision.hpp"  // abs_cot_gamma0, Eq. (6)

namespace roughcool {

namespace detail {

double root_in_alpha(const std::function<double(double)>& fn, double a, double b) {
  double fa = fn(a), fb = fn(b);
  if (fa == 0) return a;
  if (fb == 0) return b;
  if ((fa < 0) == (fb < 0)) throw SolverFailure("root_in_alpha: bracket without sign change");
  // Geometric bisection first: brackets may span hundreds of decades of alpha.
  while (b > 2.0 * a) {
    const double m = std::sqrt(a) * std::sqrt(b);
    const double fm = fn(m);
    if (fm == 0) return m;
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
      fb = fm;
    }
  }
  std::uintmax_t iters = 200;
  auto r = boost::math::tools::toms748_solve(fn, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(52), iters);
  if (iters >= 200) throw SolverFailure("root_in_alpha: TOMS 748 did not converge");
  // The sign-change end closer to the root: both ends are within 2 ulp of it.
  return 0.5 * (r.first + r.second);
}

}  // namespace detail

using detail::atan_over_y;
using detail::d_atan_over_y;
using detail::one_minus_atan_over_y_over_y2;

AsymptoticFunction::AsymptoticFunction(const Material& m) : m_(m) {
  validate(m);
  if (m.beta_min != -1.0)
    throw InvalidParameter("beta_min", "-1 (Eq. (23) assumes no floor on beta)", m.beta_min);
  e_ = eta0(m);
  c_ = abs_cot_gamma0(m);  // 0 for mu = inf, inf for mu = 0
  q_ = m.q;
  Q_ = (1.0 - q_) / q_;
  E_ = 0.5 * (1.0 - m.eps) * (1.0 + m.eps);
  if (std::isinf(m.mu) || !std::isfinite((1.0 + m.eps) * m.mu * m.mu)) {
    // mu = inf, or mu so large (>= ~1e154) that mu^2 overflows: L = +inf, and the zero of f sits where
    // c^2 x^2 <= 1e-290 is far below rounding, i.e. at the mu = inf zero (the mu -> inf answer).
    L_ = infinity;
  } else {
    // Eq. (26): L = (1+eps)/2 [(1+eps) mu^2 - (1-eps)]. Near mu2 the bracket cancels, so it is formed in
    // double-double (two-sum, fma): L keeps its relative accuracy down to mu = mu2 (1 +- 1e-16).
    auto two_sum = [](double a, double b, double& err) {
      const double s = a + b, bb = s - a;
      err = (a - (s - bb)) + (b - bb);
      return s;
    };
    double es = 0, ed = 0;
    const double s = two_sum(1.0, m.eps, es), d = two_sum(1.0, -m.eps, ed);
    const double u = s * m.mu, eu = std::fma(s, m.mu, -u);
    const double um = u * m.mu, eum = std::fma(u, m.mu, -um);
    const double bracket = (um - d) + (eum + eu * m.mu + es * m.mu * m.mu - ed);
    L_ = 0.5 * s * bracket;
  }
}

double AsymptoticFunction::large_x_coefficient() const {
  return e_ * Q_ * std::numbers::pi / (2.0 * c_);
}

// alpha = x^2 - 1 of Eq. (23): x > 1, so alpha > 0 (Eq. (25) is the limit alpha -> 0).
static void check_alpha(double alpha) {
  if (!(alpha > 0.0)) throw InvalidParameter("alpha", "(0, inf]", alpha);
}

static double check_x(double x) {
  if (!(x > 1.0) || std::isinf(x)) throw InvalidParameter("x", "(1, inf)", x);
  return (x - 1.0) * (x + 1.0);  // exact-ish: x - 1 is exact for x in (1, 2] (Sterbenz)
}

double AsymptoticFunction::f(double x) const { return f_alpha(check_x(x)); }

double AsymptoticFunction::df_dx(double x) const {
  const double alpha = check_x(x);
  return 2.0 * x * df_dalpha(alpha);
}

double AsymptoticFunction::f_alpha(double alpha) const {
  check_alpha(alpha);
  const double X2 = 1.0 + alpha;
  const double e2 = 2.0 * e_ * e_;
  const double inv_q2a = 1.0 / (q_ * q_ * alpha);
  if (c_ == 0.0) {
    // mu = inf: y = 0, arctan(y)/y -> 1, the bracket of Eq. (23) -> 2.
    return e2 * X2 * (1.0 - inv_q2a) + 2.0 * e_ * Q_ - E_;
  }
  if (!(c_ < infinity)) return -E_;  // mu = 0: no tangential impulse at all
  const double y2 = c_ * c_ * X2;
  const double w = 1.0 + y2;
  const double y = c_ * std::sqrt(X2);
  const double h = 1.0 / (1.0 / X2 + c_ * c_);  // x^2 / (1 + c^2 x^2), finite when c^2 x^2 overflows
  const double A = 1.0 / w + atan_over_y(y);
  if (y2 <= 1.0) return e2 * h * (1.0 - inv_q2a) + e_ * Q_ * A - E_;  // Eq. (23) as printed
  // y > 1: split off the limit L (Eq. 26), 2 e^2 h = 2 e^2/c^2 - 2 e^2/(c^2 w). Every remaining term is
  // O(1/x), so f keeps its relative accuracy at large x, where the fold sits near mu2.
  return L_ + (-e2 / (c_ * c_ * w) - e2 * h * inv_q2a + e_ * Q_ * A);
}

double AsymptoticFunction::df_dalpha(double alpha) const {
  check_alpha(alpha);
  const double X2 = 1.0 + alpha;
  const double e2 = 2.0 * e_ * e_;
  const double qa = q_ * alpha;
  if (c_ == 0.0) return e2 * (1.0 + 1.0 / (qa * qa));
  if (!(c_ < infinity)) return 0.0;
  const double w = 1.0 + c_ * c_ * X2;
  const double y = c_ * std::sqrt(X2);
  // d/dalpha [2e^2 h (1 - 1/(q^2 alpha))] = 2e^2/w^2 [1 + (1 + c^2 X2^2)/(q alpha)^2]: all terms positive.
  const double first = e2 / (w * w) * (1.0 + (1.0 + c_ * c_ * X2 * X2) / (qa * qa));
  // dA/dy = -2y/(1+y^2)^2 + d/dy[arctan(y)/y]; dy/dalpha = c / (2 x).
  const double dA = -2.0 * y / (w * w) + d_atan_over_y(y);
  return first + e_ * Q_ * dA * c_ / (2.0 * std::sqrt(X2));
}

double AsymptoticFunction::fold_indicator(double alpha) const {
  // Phi = F'(y)/y = 2L + 4 e^2/(q^2 c^2 alpha^2) + e Q B(y)/y, B(y)/y = at(y) + (1 - at(y))/y^2.
  const double y = c_ * std::sqrt(1.0 + alpha);
  const double t = 2.0 * e_ / (q_ * c_ * alpha);
  return 2.0 * L_ + t * t + e_ * Q_ * (atan_over_y(y) + one_minus_atan_over_y_over_y2(y));
}

double closed_form_ratio_mu_inf(const Material& m) {
  validate(m);
  const double e = eta0(m), q = m.q;
  // Eq. (24)
  const double X = q / (2.0 * e * e) *
                   ((1.0 - m.eps * m.eps) / 4.0 + e * e * (1.0 - q * q) / (q * q) - e * (1.0 - q) / q);
  // k = X + sqrt(X^2 + 1), written without cancellation for X < 0.
  const double s = std::hypot(X, 1.0);
  return X >= 0 ? X + s : 1.0 / (s - X);
}

namespace {

FixedPoint make_point(double alpha, double q, Stability s) {
  return FixedPoint{std::sqrt(1.0 + alpha), alpha, q * alpha, s};
}

// Smallest alpha_lo <= start with f(alpha_lo) < 0: f -> -inf as alpha -> 0 (Eq. 25).
double below(const AsymptoticFunction& F, double start) {
  double a = start;
  for (int i = 0; i < 1000 && a > 1e-290 && !(F.f_alpha(a) < 0); ++i) a *= 0.125;
  if (!(F.f_alpha(a) < 0)) throw SolverFailure("asymptotic_state: no alpha with f < 0 near x = 1");
  return a;
}

}  // namespace

AsymptoticState asymptotic_state(const Material& m) {
  // Elastic normal collisions with mu below ~1e-154: f is built from eta0^2 ~ mu^2, which a double cannot hold,
  // so f = 0 everywhere. There the one zero is k proportional to mu (checked from mu = 1e-10 to 1e-150 in
  // tests/test_asymptotic.cpp): the state at mu_floor, its k scaled by mu / mu_floor.
  constexpr double mu_floor = 1e-150;
  if (m.eps == 1.0 && m.mu > 0.0 && m.mu < mu_floor) {
    validate(m);
    Material at_floor = m;
    at_floor.mu = mu_floor;
    AsymptoticState st = asymptotic_state(at_floor);
    for (FixedPoint& z : st.zeros) z = make_point(z.alpha * (m.mu / mu_floor), m.q, z.stability);
    st.method = "eps = 1, mu < 1e-150: k proportional to mu, scaled from mu = 1e-150";
    return st;
  }
  const AsymptoticFunction F(m);
  AsymptoticState st;
  const double q = m.q;
  if (F.mu_zero()) {
    st.phase = Phase::smooth;
    st.method = "mu = 0: f = -(1 - eps^2)/2 is constant, no isolated zero";
    return st;
  }
  if (F.mu_infinite()) {
    // f is strictly increasing in alpha (df/dalpha = 2e^2 (1 + 1/(q alpha)^2) > 0): one zero, Eq. (24).
    const double k = closed_form_ratio_mu_inf(m);
    st.zeros.push_back(make_point(k / q, q, Stability::stable));
    st.phase = Phase::rough;
    st.method = "mu = inf: f increasing, closed form Eq. (24)";
    return st;
  }
  auto fa = [&F](double a) { return F.f_alpha(a); };
  const double L = F.limit_large_x();
  if (L >= 0) {
    // Phi > 0 everywhere (all its terms are >= 0 and B > 0): F increasing, exactly one zero.
    double hi = 1.0;
    for (int i = 0; i < 249 && !(F.f_alpha(hi) > 0); ++i) hi *= 16.0;
    if (!(F.f_alpha(hi) > 0)) throw SolverFailure("asymptotic_state: f stays <= 0 although L >= 0");
    const double lo = below(F, hi);
    st.zeros.push_back(make_point(detail::root_in_alpha(fa, lo, hi), q, Stability::stable));
    st.phase = Phase::rough;
    st.method = "L >= 0: F = (1+y^2) f strictly increasing, one zero";
    return st;
  }
  // L < 0: Phi decreases from +inf to 2L < 0; its zero alpha* is the unique maximum of F.
  double hi = 1.0, lo = 1.0;
  for (int i = 0; i < 249 && !(F.fold_indicator(hi) < 0); ++i) hi *= 16.0;
  for (int i = 0; i < 249 && !(F.fold_indicator(lo) > 0); ++i) lo *= 0.0625;
  if (!(F.fold_indicator(hi) < 0) || !(F.fold_indicator(lo) > 0))
    throw SolverFailure("asymptotic_state: could not bracket the maximum of F");
  const double astar =
      detail::root_in_alpha([&F](double a) { return F.fold_indicator(a); }, lo, hi);
  const double fmax = F.f_alpha(astar);
  st.alpha_max = astar;
  st.f_at_max = fmax;
  if (fmax < 0) {
    st.phase = Phase::smooth;
    st.method = "L < 0, max F < 0: no zero";
    return st;
  }
  if (fmax == 0) {
    st.zeros.push_back(make_point(astar, q, Stability::marginal));
    st.phase = Phase::intermediate;
    st.critical_ratio = q * astar;
    st.method = "L < 0, max F = 0: double zero (on the fold mu = mu1)";
    return st;
  }
  // Two zeros: one on each side of alpha*. f -> L < 0 as alpha -> inf.
  double up = astar * 2.0;
  for (int i = 0; i < 249 && up < 1e280 && !(F.f_alpha(up) < 0); ++i) up *= 16.0;
  if (!(F.f_alpha(up) < 0)) throw SolverFailure("asymptotic_state: f does not return below 0");
  const double a1 = detail::root_in_alpha(fa, below(F, astar), astar);
  const double a2 = detail::root_in_alpha(fa, astar, up);
  st.zeros.push_back(make_point(a1, q, Stability::stable));
  st.zeros.push_back(make_point(a2, q, Stability::unstable));
  st.phase = Phase::intermediate;
  st.critical_ratio = q * a2;
  st.method = "L < 0, max F > 0: two zeros, one each side of the maximum";
  return st;
}

}  // namespace roughcool
