#include "roughcool/theory/sonine.hpp"

#include <algorithm>
#include <Eigen/Eigenvalues>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <fmt/format.h>

#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool {

namespace {

// The polynomial algebra of the collisional moments, derived symbolically by theory/tools/sonine_moments.py:
// each rate is a combination of the impact-angle moments B[k] (docs/sonine.md).
#include "sonine_coefficients.inc"

constexpr double half_pi = 1.57079632679489661923;
constexpr double max_alpha = 1e12;
constexpr int n_moments = sonine_basic_count;
using Basic = std::array<double, n_moments>;

// The impact-angle integrand at theta in [0, pi/2]: tan(theta) = |G_t|/|G_z| in the standardised contact velocity G,
// so |g_n| = sqrt(2) cos(theta), |g_t| = sqrt(2 (1 + alpha)) sin(theta) (up to the common modulus, which eta
// ignores). eta comes from the one collision rule.
struct AngleIntegrand {
  const CollisionRule& rule;
  double u;  // sqrt(2 (1 + alpha))
  void operator()(double theta, double weight, Basic& acc) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double e = rule.eta(std::sqrt(2.0) * c, u * s);
    double cp[9], sp[9], ep[5];
    cp[0] = sp[0] = ep[0] = 1.0;
    for (int i = 1; i < 9; ++i) {
      cp[i] = cp[i - 1] * c;
      sp[i] = sp[i - 1] * s;
    }
    for (int i = 1; i < 5; ++i) ep[i] = ep[i - 1] * e;
    const double w = weight * s * c;
    for (int k = 0; k < n_moments; ++k) {
      const int* p = sonine_basic_powers[k];
      acc[k] += w * cp[p[0]] * sp[p[1]] * ep[p[2]];
    }
  }
};

// Gauss-Legendre with 15 and 30 nodes on [lo, hi]; the difference is the error estimate of the 30-node value.
template <int N>
Basic gauss_legendre(const AngleIntegrand& f, double lo, double hi) {
  using G = boost::math::quadrature::gauss<double, N>;
  const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  Basic acc{};
  const auto& x = G::abscissa();
  const auto& w = G::weights();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] == 0.0) {
      f(mid, w[i] * half, acc);
    } else {
      f(mid - half * x[i], w[i] * half, acc);
      f(mid + half * x[i], w[i] * half, acc);
    }
  }
  return acc;
}

struct BasicResult {
  Basic B{};
  double rel_error = 0;
  int pieces = 0;
};

void integrate_piece(const AngleIntegrand& f, double lo, double hi, double rel_tol, int depth, BasicResult& out) {
  const Basic coarse = gauss_legendre<15>(f, lo, hi);
  const Basic fine = gauss_legendre<30>(f, lo, hi);
  double worst = 0;
  for (int k = 0; k < n_moments; ++k) {
    const double scale = std::abs(fine[k]);
    if (scale > 0) worst = std::max(worst, std::abs(fine[k] - coarse[k]) / scale);
  }
  if (worst > rel_tol && depth < 40) {
    const double mid = 0.5 * (lo + hi);
    integrate_piece(f, lo, mid, rel_tol, depth + 1, out);
    integrate_piece(f, mid, hi, rel_tol, depth + 1, out);
    return;
  }
  for (int k = 0; k < n_moments; ++k) out.B[k] += fine[k];
  out.rel_error = std::max(out.rel_error, worst);
  ++out.pieces;
}

BasicResult basic_moments(const Material& m, double alpha, double rel_tol) {
  const CollisionRule rule(m);
  const double u = std::sqrt(2.0 * (1.0 + alpha));
  const AngleIntegrand f{rule, u};
  // Kinks of eta(theta): (mu/2)(1+eps) sqrt(2) cos / (u sin) = e, i.e. tan(theta) = mu (1+eps) / (sqrt(2) u e).
  std::vector<double> cuts{0.0, half_pi};
  for (double e : {eta0(m), eta_min(m)}) {
    if (!(e > 0.0) || std::isinf(m.mu) || !(m.mu > 0.0)) continue;
    const double t = std::atan2(m.mu * (1.0 + m.eps), std::sqrt(2.0) * u * e);
    if (t > 0.0 && t < half_pi) cuts.push_back(t);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  BasicResult out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) integrate_piece(f, cuts[i], cuts[i + 1], rel_tol, 0, out);
  // Relative errors add over pieces no worse than the largest of them (non-negative integrands).
  return out;
}

bool no_spin(const Material& m) {
  // eta = 0 for every contact: no torque is ever exerted (mu = 0 without a floor; beta0 = -1 is not a material).
  return (m.mu == 0.0 && eta_min(m) == 0.0) || eta0(m) == 0.0;
}

// The cumulant equations linearised at fixed alpha: E = c + M a, products of cumulants dropped.
struct Linearised {
  std::array<double, 3> c{};
  std::array<std::array<double, 3>, 3> M{};
  // g(a) = d ln alpha / ds = rho_R / (q alpha) - rho_T, linear in a: g0 + sum g[j] a_j.
  double g0 = 0;
  std::array<double, 3> g{};
  double rho_T0 = 0;
  std::array<double, 3> rho_T{};
};

Linearised linearise(const SonineMoments& mo) {
  const double al = mo.alpha;
  const auto& J = mo.J;
  auto idx = [](SonineMoment s) { return static_cast<int>(s); };
  Linearised L;
  // rho_T = J_v2 / 3, rho_R / (q alpha) = J_w2 / (12 alpha).
  std::array<double, 4> rT, rR;
  for (int j = 0; j < 4; ++j) {
    rT[j] = J[idx(SonineMoment::v2)][j] / 3.0;
    rR[j] = J[idx(SonineMoment::w2)][j] / (12.0 * al);
  }
  L.rho_T0 = rT[0];
  for (int j = 0; j < 3; ++j) L.rho_T[j] = rT[j + 1];
  L.g0 = rR[0] - rT[0];
  for (int j = 0; j < 3; ++j) L.g[j] = rR[j + 1] - rT[j + 1];
  // a20: J_v4 / 15 - 2 (1 + a20) rho_T;  a02: J_w4 / (240 alpha^2) - 2 (1 + a02) rho_R/(q alpha);
  // a11: J_v2w2 / (36 alpha) - (1 + a11) (rho_T + rho_R/(q alpha)).
  std::array<double, 4> e1, e2, e3;
  for (int j = 0; j < 4; ++j) {
    e1[j] = J[idx(SonineMoment::v4)][j] / 15.0 - 2.0 * rT[j];
    e2[j] = J[idx(SonineMoment::w4)][j] / (240.0 * al * al) - 2.0 * rR[j];
    e3[j] = J[idx(SonineMoment::v2w2)][j] / (36.0 * al) - (rT[j] + rR[j]);
  }
  L.c = {e1[0], e2[0], e3[0]};
  for (int j = 0; j < 3; ++j) {
    L.M[0][j] = e1[j + 1];
    L.M[1][j] = e2[j + 1];
    L.M[2][j] = e3[j + 1];
  }
  L.M[0][0] -= 2.0 * rT[0];
  L.M[1][1] -= 2.0 * rR[0];
  L.M[2][2] -= rT[0] + rR[0];
  return L;
}

double det3(const std::array<std::array<double, 3>, 3>& A) {
  return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
         A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
}

// M a = -c by Cramer's rule: a_k = num[k] / det. The stationary ratio is a zero of
//   h = det (g0 + g . a) = g0 det + g . num,
// which, unlike g0 + g . a, has no poles where M is singular at some alpha (docs/sonine.md).
struct Cramer {
  double det = 0;
  std::array<double, 3> num{};
  double h(const Linearised& L) const { return L.g0 * det + L.g[0] * num[0] + L.g[1] * num[1] + L.g[2] * num[2]; }
  std::optional<std::array<double, 3>> a(const Linearised& L) const {
    double norm = 0;
    for (const auto& r : L.M)
      for (double x : r) norm = std::max(norm, std::abs(x));
    if (!(std::abs(det) > 1e-13 * norm * norm * norm)) return std::nullopt;
    return std::array<double, 3>{num[0] / det, num[1] / det, num[2] / det};
  }
};
Cramer cramer(const Linearised& L) {
  Cramer c;
  c.det = det3(L.M);
  for (int k = 0; k < 3; ++k) {
    auto A = L.M;
    for (int i = 0; i < 3; ++i) A[i][k] = -L.c[i];
    c.num[k] = det3(A);
  }
  return c;
}

}  // namespace

// Below q = 1e-3 the quadrature of the moments does not reach its tolerance (q = 1e-4: error estimate 1e-2 against
// 1e-12) or takes minutes (q = 1e-9 and below): refused, rather than failing late or not ending.
namespace {

constexpr double sonine_min_q = 1e-3;

void validate_material(const Material& m) {
  validate(m);
  if (!(m.q >= sonine_min_q)) throw InvalidParameter("q", "[1e-3, 2/3] for the Sonine theory", m.q);
}

}  // namespace

void validate(const SonineOptions& opt) {
  if (!(opt.rel_tol >= 1e-14 && opt.rel_tol <= 1e-2)) throw InvalidParameter("rel_tol", "[1e-14, 1e-2]", opt.rel_tol);
}

SonineMoments sonine_moments(const Material& m, double alpha, const SonineOptions& opt) {
  validate_material(m);
  validate(opt);
  if (!(alpha >= 0.0 && alpha <= max_alpha)) throw InvalidParameter("alpha", "[0, 1e12]", alpha);
  const BasicResult b = basic_moments(m, alpha, opt.rel_tol);
  if (!(b.rel_error <= 10.0 * opt.rel_tol))
    throw SolverFailure(fmt::format("Sonine moments: relative error estimate {:.3g} above tolerance {:.3g} (alpha = {})",
                                    b.rel_error, opt.rel_tol, alpha));
  double raw[sonine_rate_count];
  sonine_rates(std::sqrt(alpha), m.eps, m.q, b.B.data(), raw);
  SonineMoments mo;
  mo.alpha = alpha;
  mo.rel_error = b.rel_error;
  mo.pieces = b.pieces;
  // raw: 5 moments x (1, three weights of sphere 1, three of sphere 2); a cumulant multiplies both spheres' weights.
  for (int p = 0; p < 5; ++p) {
    const double* r = raw + 7 * p;
    mo.J[p] = {r[0], r[1] + r[4], r[2] + r[5], r[3] + r[6]};
  }
  return mo;
}

SonineFlow sonine_flow(const SonineMoments& mo, double q, const SonineCumulants& a) {
  SonineFlow f;
  const double al = mo.alpha;
  f.rho_T = mo.rate(SonineMoment::v2, a) / 3.0;
  f.rho_R = q * mo.rate(SonineMoment::w2, a) / 12.0;
  f.dalpha = f.rho_R / q - al * f.rho_T;
  const double rot = f.rho_R / (q * al);  // d ln R / ds
  f.da.a20 = mo.rate(SonineMoment::v4, a) / 15.0 - 2.0 * (1.0 + a.a20) * f.rho_T;
  f.da.a02 = mo.rate(SonineMoment::w4, a) / (240.0 * al * al) - 2.0 * (1.0 + a.a02) * rot;
  f.da.a11 = mo.rate(SonineMoment::v2w2, a) / (36.0 * al) - (1.0 + a.a11) * (f.rho_T + rot);
  return f;
}

SonineStationary sonine_stationary(const Material& m, const SonineOptions& opt) {
  validate_material(m);
  validate(opt);
  SonineStationary st;
  auto moments = [&](double alpha) {
    ++st.evaluations;
    SonineMoments mo = sonine_moments(m, alpha, opt);
    st.rel_error = std::max(st.rel_error, mo.rel_error);
    return mo;
  };
  if (no_spin(m)) {
    // Translation decouples from the spins: the a20 equation alone, at any alpha (its coefficients do not depend
    // on it when eta = 0).
    const Linearised L = linearise(moments(1.0));
    st.a20 = -L.c[0] / L.M[0][0];
    st.cooling_rate = -(L.rho_T0 + L.rho_T[0] * *st.a20);
    st.reason = "no spin: with mu = 0 (and no floor) collisions exert no torque, so the rotational temperature "
                "keeps its initial value and theta, a02, a11 are not set by collisions";
    return st;
  }
  // The linearised flow in (x = ln alpha, a20, a02, a11): dx/ds = g0 + g . a, da/ds = c + M a. Its zeros: h(x) = 0
  // on a log grid of alpha, refined by TOMS 748; the Gaussian theory is g0 = 0.
  auto lin_at = [&](double x) { return linearise(moments(std::exp(x))); };
  const double x_lo = std::log(1e-8), x_hi = std::log(1e8);
  const int n_grid = 129;
  std::vector<double> xs, hs, g0s;
  for (int i = 0; i < n_grid; ++i) {
    const double x = x_lo + (x_hi - x_lo) * i / (n_grid - 1);
    const Linearised L = lin_at(x);
    xs.push_back(x);
    hs.push_back(cramer(L).h(L));
    g0s.push_back(L.g0);
  }
  auto refine = [&](int i, bool gauss) {
    auto f = [&](double x) {
      const Linearised L = lin_at(x);
      return gauss ? L.g0 : cramer(L).h(L);
    };
    const double f0 = gauss ? g0s[i] : hs[i], f1 = gauss ? g0s[i + 1] : hs[i + 1];
    if (f0 == 0.0) return xs[i];
    if (f1 == 0.0) return xs[i + 1];
    boost::uintmax_t iters = 100;
    auto tol = [](double a, double b) { return std::abs(a - b) <= 1e-14 * std::max(1.0, std::abs(a)); };
    const auto r = boost::math::tools::toms748_solve(f, xs[i], xs[i + 1], f0, f1, tol, iters);
    return 0.5 * (r.first + r.second);
  };
  auto crossings = [&](const std::vector<double>& f) {
    std::vector<int> out;
    for (int i = 0; i + 1 < n_grid; ++i)
      if (std::isfinite(f[i]) && std::isfinite(f[i + 1]) && (f[i] > 0) != (f[i + 1] > 0)) out.push_back(i);
    return out;
  };
  for (int i : crossings(g0s))
    if (g0s[i] > 0 && !st.gaussian_theta) st.gaussian_theta = m.q * std::exp(refine(i, true));

  // Each zero with its cumulants and the largest real part of the eigenvalues of the flow's Jacobian there.
  struct Zero {
    double alpha;
    std::array<double, 3> a;
    double growth;
  };
  std::vector<Zero> found;
  for (int i : crossings(hs)) {
    const double x = refine(i, false);
    const Linearised L = lin_at(x);
    const auto a = cramer(L).a(L);
    if (!a) continue;  // a common zero of det M and h: not a stationary state of the linearised equations
    auto flow = [&](const Linearised& K, const std::array<double, 3>& c, Eigen::Vector4d& out) {
      out[0] = K.g0 + K.g[0] * c[0] + K.g[1] * c[1] + K.g[2] * c[2];
      for (int r = 0; r < 3; ++r) out[r + 1] = K.c[r] + K.M[r][0] * c[0] + K.M[r][1] * c[1] + K.M[r][2] * c[2];
    };
    Eigen::Matrix4d J;
    const double dx = 1e-5;
    Eigen::Vector4d fp, fm;
    flow(lin_at(x + dx), *a, fp);
    flow(lin_at(x - dx), *a, fm);
    J.col(0) = (fp - fm) / (2 * dx);
    for (int k = 0; k < 3; ++k) {
      J(0, k + 1) = L.g[k];
      for (int r = 0; r < 3; ++r) J(r + 1, k + 1) = L.M[r][k];
    }
    const Eigen::Vector4cd ev = J.eigenvalues();
    double growth = -infinity;
    for (int k = 0; k < 4; ++k) growth = std::max(growth, ev[k].real());
    found.push_back({std::exp(x), *a, growth});
  }
  // d ln alpha / ds with the cumulants the linearised equations give at fixed alpha (NaN where M is singular).
  auto g_lin = [&](double x) {
    const Linearised L = lin_at(x);
    const Cramer c = cramer(L);
    return c.a(L) ? c.h(L) / c.det : NAN;
  };
  // Of the attracting zeros the one nearest to Gaussian statistics (smallest max |a|); the others are reported as
  // unstable_theta only when they repel.
  auto size = [](const Zero& z) { return std::max({std::abs(z.a[0]), std::abs(z.a[1]), std::abs(z.a[2])}); };
  const Zero* chosen = nullptr;
  for (const Zero& z : found)
    if (z.growth < 0 && (!chosen || size(z) < size(*chosen))) chosen = &z;
  for (const Zero& z : found)
    if (z.growth >= 0 && chosen && !st.unstable_theta) st.unstable_theta = m.q * z.alpha;
  if (!chosen) {
    st.closure_breaks = true;
    if (!found.empty()) {
      const Zero& z = found.front();
      st.reason = fmt::format("no stable stationary state: the linearised equations are stationary at theta = {:.6g} "
                              "(a20 = {:.4g}, a02 = {:.4g}, a11 = {:.4g}) but a perturbation grows there at rate {:.3g} "
                              "per unit s, so the cumulants run away",
                              m.q * z.alpha, z.a[0], z.a[1], z.a[2], z.growth);
      st.unstable_theta = m.q * z.alpha;
    } else if (g_lin(x_hi) > 0) {
      st.reason = "no stationary state: R/T grows without bound (rotational energy outlasts translational)";
    } else if (g_lin(x_lo) < 0) {
      st.reason = "no stationary state: R/T decays to 0";
    } else {
      st.reason = "no stationary state: the linearised equations have no zero for R/T in [1e-8 q, 1e8 q]";
    }
    st.closure_reason = st.reason;
    return st;
  }
  const Linearised L = linearise(moments(chosen->alpha));
  const std::array<double, 3>& a = chosen->a;
  st.theta = m.q * chosen->alpha;
  st.a20 = a[0];
  st.a02 = a[1];
  st.a11 = a[2];
  st.growth_rate = chosen->growth;
  st.cooling_rate = -(L.rho_T0 + L.rho_T[0] * a[0] + L.rho_T[1] * a[1] + L.rho_T[2] * a[2]);
  const char* names[3] = {"a20", "a02", "a11"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(a[k]) > sonine_cumulant_bound && !st.closure_breaks) {
      st.closure_breaks = true;
      st.closure_reason = fmt::format("|{}| = {:.3g} > {}: the fourth moments are far from Gaussian and the first "
                                      "Sonine approximation does not hold",
                                      names[k], std::abs(a[k]), sonine_cumulant_bound);
    }
  return st;
}

SonineTrajectory sonine_trajectory(const Material& m, const SonineStart& start, std::span<const double> taus,
                                   const SonineOptions& opt, const OdeOptions& ode) {
  validate_material(m);
  validate(opt);
  validate(ode);
  if (!(start.r0 > 0.0 && start.r0 <= 1e6)) throw InvalidParameter("r0", "(0, 1e6] (integrated in ln R: start from a small R0, not 0)", start.r0);
  for (double c : {start.a.a20, start.a.a02, start.a.a11})
    if (!(std::abs(c) <= sonine_cumulant_bound)) throw InvalidParameter("initial cumulant", "[-1, 1]", c);
  if (taus.empty()) throw InvalidParameter("tau", "at least one output time", "none");
  // The last time first, so that a grid reaching too far is refused by its end, not by a point inside it.
  if (!(taus.back() <= 1e12)) throw InvalidParameter("tau", "strictly increasing, in [0, 1e12]", taus.back());
  for (std::size_t i = 0; i < taus.size(); ++i)
    if (!(taus[i] >= 0.0 && taus[i] <= 1e12) || (i > 0 && !(taus[i] > taus[i - 1])))
      throw InvalidParameter("tau", "strictly increasing, in [0, 1e12]", taus[i]);
  SonineTrajectory tr;
  const double q = m.q;
  // y = (ln T, ln R, a20, a02, a11) in tau: d/dtau = sqrt(T) d/ds.
  OdeProblem p;
  p.dim = 5;
  p.rhs = [&](double, std::span<const double> y, std::span<double> dy) {
    const double alpha = std::clamp(std::exp(y[1] - y[0]) / q, 1e-300, max_alpha);
    const SonineCumulants a{y[2], y[3], y[4]};
    const SonineFlow f = sonine_flow(sonine_moments(m, alpha, opt), q, a);
    const double st = std::exp(0.5 * y[0]);
    dy[0] = st * f.rho_T;
    dy[1] = st * f.rho_R / (q * alpha);
    dy[2] = st * f.da.a20;
    dy[3] = st * f.da.a02;
    dy[4] = st * f.da.a11;
  };
  const std::vector<double> y0{0.0, std::log(start.r0), start.a.a20, start.a.a02, start.a.a11};
  auto observe = [&](double t, std::span<const double> y) {
    tr.points.push_back({t, std::exp(y[0]), std::exp(y[1]), {y[2], y[3], y[4]}});
  };
  auto stop = [&](double t, std::span<const double> y) {
    const double alpha = std::exp(y[1] - y[0]) / q;
    if (!(alpha <= max_alpha) || !(alpha >= 1e-12)) {
      tr.breakdown_tau = t;
      tr.reason = fmt::format("R/(q T) = {:.3g} left [1e-12, 1e12]: the ratio runs away", alpha);
      return true;
    }
    for (int k = 2; k < 5; ++k)
      if (!(std::abs(y[k]) <= sonine_cumulant_bound)) {
        tr.breakdown_tau = t;
        tr.reason = fmt::format("a cumulant reached {:.3g}, beyond {}: the closure breaks", y[k], sonine_cumulant_bound);
        return true;
      }
    return false;
  };
  tr.stats = integrate_until(p, 0.0, y0, taus, ode, observe, stop);
  return tr;
}

namespace {
nlohmann::ordered_json optional_value(const std::optional<double>& x) {
  return x ? json_number(*x) : nlohmann::ordered_json();
}
nlohmann::ordered_json reason_value(const std::string& why) {
  return why.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(why);
}
constexpr const char* model_text =
    "first Sonine approximation (cumulants a20, a02, a11) of the homogeneous Boltzmann-Enskog equation, Walton rule "
    "(docs/sonine.md)";
constexpr const char* method_text =
    "collisional moments: polynomial algebra done symbolically, impact-angle integrals of eta by adaptive "
    "Gauss-Legendre between the kinks of eta";
}  // namespace

nlohmann::ordered_json sonine_json(const SonineStationary& s) {
  nlohmann::ordered_json j;
  j["theta"] = optional_value(s.theta);
  j["a20"] = optional_value(s.a20);
  j["a02"] = optional_value(s.a02);
  j["a11"] = optional_value(s.a11);
  j["reason"] = reason_value(s.reason);
  j["closure_breaks"] = s.closure_breaks;
  j["closure_reason"] = reason_value(s.closure_reason);
  j["gaussian_theta"] = optional_value(s.gaussian_theta);
  j["unstable_theta"] = optional_value(s.unstable_theta);
  j["cooling_rate"] = optional_value(s.cooling_rate);
  j["growth_rate"] = optional_value(s.growth_rate);
  return j;
}

Provenance sonine_provenance(const Material& m, const SonineOptions& opt, const SonineStationary& s) {
  Provenance p = Provenance::for_command("sonine");
  p.material(m)
      .set("model", std::string(model_text) + "; stationary state with all products of cumulants dropped")
      .set("method", std::string(method_text) + "; theta by TOMS 748 on a log grid of R/T")
      .set("rel_tol", opt.rel_tol)
      .set("quadrature_error", s.rel_error)
      .set("evaluations", s.evaluations)
      .set("seed", nullptr);
  return p;
}

std::string closure_text(const SonineTrajectory& t) { return t.breakdown_tau ? t.reason : std::string("holds"); }

Provenance sonine_provenance(const Material& m, const SonineOptions& opt, const SonineStart& start,
                             const SonineTrajectory& t) {
  Provenance p = Provenance::for_command("sonine");
  p.material(m)
      .set("model", std::string(model_text) + "; products of cumulants kept as the moment algebra gives them")
      .set("method", std::string(method_text) + "; ODE: CVODE BDF, rtol 1e-10")
      .set("rel_tol", opt.rel_tol)
      .set("T0", 1.0)
      .set("R0", start.r0)
      .set("closure", closure_text(t))
      .set("breakdown_tau", optional_value(t.breakdown_tau))
      .set("seed", nullptr);
  return p;
}

}  // namespace roughcool
