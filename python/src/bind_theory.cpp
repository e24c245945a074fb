// The theory functions: rates, cool, ratio, mu1, phase. Each mirrors the command of the same name (its keywords
// are the command's options, its dict keys those of the command's --json output) and calls the library.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <optional>
#include <thread>

#include "common.hpp"
#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_montecarlo.hpp"
#include "roughcool/theory/hcs_quadrature.hpp"
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/phase_boundary.hpp"
#include "roughcool/theory/tagged_spinner.hpp"

namespace roughcool::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Below this many states one thread is quicker than starting more.
constexpr py::ssize_t min_states_per_thread = 1 << 14;

// Runs body(begin, end) over [0, n) on up to `threads` threads (0 = all cores).
template <class Body>
void parallel_for(py::ssize_t n, int threads, Body&& body) {
  int t = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  t = static_cast<int>(std::min<py::ssize_t>(t, std::max<py::ssize_t>(1, n / min_states_per_thread)));
  if (t <= 1) {
    body(py::ssize_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  for (int k = 0; k < t; ++k) pool.emplace_back([&, k] { body(n * k / t, n * (k + 1) / t); });
  for (auto& th : pool) th.join();
}

// The six outputs of rates() for the closed form.
struct RateOutputs {
  double *dT, *dR, *dlnT, *aT, *aR, *alpha;
};

// The closed-form rates of the states [lo, hi) (validated already).
void closed_rates(const ReducedRateFunction& f, const double* t, const double* r, const RateOutputs& o,
                  py::ssize_t lo, py::ssize_t hi) {
  const double q = f.material().q;
  for (py::ssize_t i = lo; i < hi; ++i) {
    const double a = r[i] / (q * t[i]);
    const HcsRates x = rates_at_state(f(a), t[i], r[i]);
    o.dT[i] = x.dT_dtau, o.dR[i] = x.dR_dtau, o.dlnT[i] = x.dlnT_dtau;
    o.aT[i] = x.reduced.trans, o.aR[i] = x.reduced.rot, o.alpha[i] = a;
  }
}

// A number or an array as a numpy array of its shape; 0-d results go back as floats.
py::object result(Array a, bool scalar) { return scalar ? py::object(py::float_(a.data()[0])) : py::object(a); }

py::dict rates(const py::object& T_in, const py::object& R_in, double eps, double mu, double beta0, double q,
               double beta_min, const std::string& method_name, const py::object& samples_in,
               const py::object& seed_in, double kappa, int threads) {
  const Material m = material(eps, mu, beta0, q, beta_min);
  const RateMethod method = enum_arg<RateMethod>("method", method_name);
  if (!(std::isfinite(kappa) && kappa >= 0.0)) throw InvalidParameter("kappa", "[0, inf)", kappa);
  if (kappa > 0.0 && method != RateMethod::montecarlo)
    throw InvalidParameter("kappa", "0 unless method='montecarlo' (cohesion has no closed form)", kappa);
  if (threads < 0) throw InvalidParameter("threads", ">= 0 (0 = all cores)", threads);
  MonteCarloOptions mo;
  mo.samples = count_arg("samples", samples_in, 2, 1e9);
  mo.seed = seed_arg("seed", seed_in);
  mo.cohesion.kappa = kappa;

  const py::module_ np = py::module_::import("numpy");
  const py::tuple b = np.attr("broadcast_arrays")(np.attr("asarray")(T_in, "float64"),
                                                  np.attr("asarray")(R_in, "float64"));
  const Array T = Array::ensure(b[0]), R = Array::ensure(b[1]);
  const bool scalar = T.ndim() == 0;
  const std::vector<py::ssize_t> shape(T.shape(), T.shape() + T.ndim());
  const py::ssize_t n = T.size();
  Array dT(shape), dR(shape), dlnT(shape), aT(shape), aR(shape), alpha(shape), seT, seR, seaT, seaR;
  if (method == RateMethod::montecarlo) seT = Array(shape), seR = Array(shape), seaT = Array(shape), seaR = Array(shape);
  const double *t = T.data(), *r = R.data();
  for (py::ssize_t i = 0; i < n; ++i) validate_state(t[i], r[i]);  // the first bad state, before any work
  {
    py::gil_scoped_release release;
    double *odT = dT.mutable_data(), *odR = dR.mutable_data(), *odl = dlnT.mutable_data();
    double *oaT = aT.mutable_data(), *oaR = aR.mutable_data(), *oal = alpha.mutable_data();
    switch (method) {
      case RateMethod::closed: {
        const ReducedRateFunction f(m);
        const RateOutputs o{odT, odR, odl, oaT, oaR, oal};
        parallel_for(n, threads, [&](py::ssize_t lo, py::ssize_t hi) { closed_rates(f, t, r, o, lo, hi); });
        break;
      }
      case RateMethod::quadrature:
        for (py::ssize_t i = 0; i < n; ++i) {
          const double a = r[i] / (m.q * t[i]);
          const HcsRates x = rates_at_state(hcs_reduced_rates_quadrature(m, a, QuadratureOptions{}).reduced, t[i], r[i]);
          odT[i] = x.dT_dtau, odR[i] = x.dR_dtau, odl[i] = x.dlnT_dtau;
          oaT[i] = x.reduced.trans, oaR[i] = x.reduced.rot, oal[i] = a;
        }
        break;
      case RateMethod::montecarlo:
        for (py::ssize_t i = 0; i < n; ++i) {
          const MonteCarloRates x = hcs_rates_montecarlo(m, t[i], r[i], mo);
          odT[i] = x.dT_dtau, odR[i] = x.dR_dtau, odl[i] = std::sqrt(t[i]) * x.reduced.trans;
          oaT[i] = x.reduced.trans, oaR[i] = x.reduced.rot, oal[i] = r[i] / (m.q * t[i]);
          seT.mutable_data()[i] = x.se_dT, seR.mutable_data()[i] = x.se_dR;
          seaT.mutable_data()[i] = x.reduced_se.trans, seaR.mutable_data()[i] = x.reduced_se.rot;
        }
        break;
    }
  }
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(aT.data()[i]) || !std::isfinite(aR.data()[i]))
      throw SolverFailure(fmt::format("rates: non-finite result a_T = {}, a_R = {}", aT.data()[i], aR.data()[i]));

  Provenance meta = Provenance::for_command("rates");
  meta.material(m).set("model", "homogeneous cooling state, Eq. (18) (Gaussian velocities and spins)");
  meta.set("units", "T = T_tr/T_tr(0), R = T_rot/T_tr(0), tau = nu sqrt(T_tr(0)) t");
  meta.set("method", std::string(enum_name(method)));
  if (method == RateMethod::montecarlo)
    meta.set("samples", mo.samples).set("seed", mo.seed).set("stream", 0).set("kappa", kappa);
  py::dict d;
  d["dT_dtau"] = result(dT, scalar);
  d["dR_dtau"] = result(dR, scalar);
  d["dlnT_dtau"] = result(dlnT, scalar);
  py::dict reduced;
  reduced["a_T"] = result(aT, scalar);
  reduced["a_R"] = result(aR, scalar);
  d["reduced"] = reduced;
  d["alpha"] = result(alpha, scalar);
  if (method == RateMethod::montecarlo) {
    py::dict se;
    se["dT_dtau"] = result(seT, scalar);
    se["dR_dtau"] = result(seR, scalar);
    se["a_T"] = result(seaT, scalar);
    se["a_R"] = result(seaR, scalar);
    d["std_error"] = se;
  }
  d["provenance"] = provenance_dict(meta);
  return d;
}

struct CoolCall {
  Material m;
  double T0 = 1, R0 = 0;
  std::vector<double> tau;
  CoolingOptions o;
};

CoolCall cool_call(double eps, double mu, double beta0, double q, double beta_min, double T0, double R0,
                   const py::object& tau, const py::object& tau_min, const py::object& tau_max,
                   const py::object& points, const std::string& method, double rtol, double atol, double rk4_step,
                   const std::string& model) {
  CoolCall c;
  c.m = material(eps, mu, beta0, q, beta_min);
  c.T0 = T0;
  c.R0 = R0;
  c.o.method = enum_arg<OdeMethod>("method", method);
  c.o.model = enum_arg<CoolingModel>("model", model);
  c.o.rtol = rtol;
  c.o.atol = atol;
  c.o.rk4_step = rk4_step;
  c.tau = output_times(tau, tau_min, tau_max, points);
  return c;
}

py::dict cool_result(const CoolCall& c, const CoolingResult& r) {
  const Provenance meta = cooling_provenance(c.m, c.T0, c.R0, c.o, r);
  const auto n = static_cast<py::ssize_t>(r.points.size());
  py::array_t<double> tau(n), T(n), R(n), RT(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const CoolingPoint& p = r.points[static_cast<std::size_t>(i)];
    tau.mutable_data()[i] = p.tau, T.mutable_data()[i] = p.T, R.mutable_data()[i] = p.R;
    RT.mutable_data()[i] = p.R / p.T;
  }
  py::dict d;
  d["tau"] = tau;
  d["T"] = T;
  d["R"] = R;
  d["R_over_T"] = RT;
  d["model"] = std::string(enum_name(r.model));
  d["model_error_bound"] = r.model_error_bound;
  d["fixed_point_from_tau"] = r.fixed_point_from_tau;
  d["provenance"] = provenance_dict(meta);
  return d;
}

#define ROUGHCOOL_COOL_ARGS                                                                                   \
  ROUGHCOOL_MATERIAL_ARGS, py::arg("T0") = 1.0, py::arg("R0") = 0.0, py::arg("tau") = py::none(),           \
      py::arg("tau_min") = py::none(), py::arg("tau_max") = py::none(), py::arg("points") = py::none(),     \
      py::arg("method") = std::string(enum_name(CoolingOptions{}.method)), py::arg("rtol") = CoolingOptions{}.rtol, \
      py::arg("atol") = CoolingOptions{}.atol, py::arg("rk4_step") = CoolingOptions{}.rk4_step,             \
      py::arg("model") = std::string(enum_name(CoolingOptions{}.model))

py::dict cool_py(double eps, double mu, double beta0, double q, double beta_min, double T0, double R0,
                 const py::object& tau, const py::object& tau_min, const py::object& tau_max, const py::object& points,
                 const std::string& method, double rtol, double atol, double rk4_step, const std::string& model) {
  const CoolCall c = cool_call(eps, mu, beta0, q, beta_min, T0, R0, tau, tau_min, tau_max, points, method, rtol, atol,
                               rk4_step, model);
  const CoolingResult r = [&] {
    py::gil_scoped_release release;
    return cool(c.m, c.T0, c.R0, c.tau, c.o);
  }();
  return cool_result(c, r);
}

// Seconds of each of `repeats` cool() calls timed inside C++ (the benchmark's "C++ call").
std::vector<double> cool_seconds(int repeats, double eps, double mu, double beta0, double q, double beta_min,
                                 double T0, double R0, const py::object& tau, const py::object& tau_min,
                                 const py::object& tau_max, const py::object& points, const std::string& method,
                                 double rtol, double atol, double rk4_step, const std::string& model) {
  const CoolCall c = cool_call(eps, mu, beta0, q, beta_min, T0, R0, tau, tau_min, tau_max, points, method, rtol, atol,
                               rk4_step, model);
  std::vector<double> s;
  py::gil_scoped_release release;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const CoolingResult r = cool(c.m, c.T0, c.R0, c.tau, c.o);
    s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (r.points.empty()) s.back() = -1;  // keeps the call from being optimised away
  }
  return s;
}

// Wall and processor seconds of each of `repeats` evaluations of the closed-form rates at the states (T, R), one
// thread, into buffers written before (no page faults, no conversions): the library's part of a rates() call.
std::vector<std::pair<double, double>> rates_seconds(const py::object& T_in, const py::object& R_in, int repeats,
                                                     double eps, double mu, double beta0, double q, double beta_min) {
  const ReducedRateFunction f(material(eps, mu, beta0, q, beta_min));
  const Array T = Array::ensure(T_in), R = Array::ensure(R_in);
  if (!T || !R || T.size() != R.size()) throw InputError("_rates_seconds: T and R are arrays of one size");
  const py::ssize_t n = T.size();
  for (py::ssize_t i = 0; i < n; ++i) validate_state(T.data()[i], R.data()[i]);
  std::vector<double> buf(6 * static_cast<std::size_t>(n), 1.0);
  const RateOutputs o{buf.data(), buf.data() + n, buf.data() + 2 * n, buf.data() + 3 * n, buf.data() + 4 * n,
                      buf.data() + 5 * n};
  const auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  std::vector<std::pair<double, double>> s;
  py::gil_scoped_release release;
  for (int k = 0; k < repeats; ++k) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = cpu_now();
    closed_rates(f, T.data(), R.data(), o, 0, n);
    s.emplace_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(), cpu_now() - c0);
    if (!std::isfinite(buf[0])) s.back().first = -1;  // keeps the work from being optimised away
  }
  return s;
}

py::dict ratio_py(double eps, double mu, double beta0, double q, double beta_min) {
  const Material m = material(eps, mu, beta0, q, beta_min);
  const AsymptoticState st = asymptotic_state(m);
  const double limit = AsymptoticFunction(m).limit_large_x();
  Provenance meta = Provenance::for_command("ratio");
  meta.material(m)
      .set("model", "HCS Eqs. (18), (23)-(27) of Herbst, Huthmann & Zippelius (2000)")
      .set("method", std::string("zero count from the unique maximum of (1+y^2) f (docs/phase.md); ") + st.method)
      .set("tolerance", "TOMS 748 on alpha = x^2 - 1 to 52 bits");
  std::vector<double> k, x;
  py::list stability;
  for (const auto& z : st.zeros) {
    k.push_back(z.k);
    x.push_back(z.x);
    stability.append(std::string(enum_name(z.stability)));
  }
  py::dict d;
  d["k"] = to_array(k);
  d["x"] = to_array(x);
  d["stability"] = stability;
  d["phase"] = std::string(enum_name(st.phase));
  d["critical_ratio"] = st.critical_ratio ? py::object(py::float_(*st.critical_ratio)) : py::object(py::none());
  d["limit_large_x"] = limit;
  d["provenance"] = provenance_dict(meta);
  return d;
}

py::dict fold_dict(const FoldPoint& p) {
  py::dict d;
  d["mu1"] = p.mu1;
  d["x_fold"] = p.x_fold;
  d["k_fold"] = p.q * p.alpha;
  d["mu2"] = p.mu2;
  d["newton_iterations"] = p.newton_iterations;
  d["residual_f"] = p.residual_f;
  d["residual_dfdx"] = p.residual_dfdx;
  return d;
}

py::dict mu1_py(double eps, double beta0, double q) {
  const FoldOptions fo;
  const FoldPoint p = [&] {
    py::gil_scoped_release release;
    return mu1_fold(eps, beta0, q, fo);
  }();
  Provenance meta = Provenance::for_command("mu1");
  meta.set("eps", eps).set("beta0", beta0).set("q", q)
      .set("model", "fold of Eq. (23): f = 0 and df/dx = 0")
      .set("method", "global bracket on sign of max (1+y^2) f over all x > 1, then Newton on (log alpha, log mu)")
      .set("tolerance", fo.rel_tol);
  py::dict d = fold_dict(p);
  d["provenance"] = provenance_dict(meta);
  return d;
}

// mu1 along a line of eps (beta0 fixed) or of beta0 (eps fixed), the library's continuation for two or more values.
std::vector<FoldPoint> line(ContinuationParameter vary, double fixed, const std::vector<double>& values, double q) {
  const bool in_eps = vary == ContinuationParameter::eps;
  if (values.size() == 1) return {in_eps ? mu1_fold(values[0], fixed, q) : mu1_fold(fixed, values[0], q)};
  if (values.empty()) return {};
  return in_eps ? phase_line(fixed, values, q) : phase_line_beta0(fixed, values, q);
}

// The columns of `roughcool phase --escape` over a line: one row per point and friction value of its rough phase.
py::dict escape_columns(const std::vector<FoldPoint>& line, bool in_eps, double size, double mu_max, int mu_points,
                        Provenance& meta) {
  if (!(mu_max > 0.0 && mu_max <= 1e6)) throw InvalidParameter("mu_max", "(0, 1e6]", mu_max);
  std::vector<double> mus(static_cast<std::size_t>(mu_points));
  for (int j = 0; j < mu_points; ++j) mus[static_cast<std::size_t>(j)] = mu_max * (j + 1) / mu_points;
  const std::vector<EscapePoint> pts = [&] {
    py::gil_scoped_release release;
    return rough_phase_escape(line, mus, size);
  }();
  const auto n = static_cast<py::ssize_t>(pts.size());
  const double inf = std::numeric_limits<double>::infinity();
  py::array_t<double> x(n), m1(n), m2(n), mu(n), threshold(n), fraction(n), expected(n), tau_n(n), tau_inf(n);
  py::array_t<int> escapes(n);
  py::array_t<bool> band(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const EscapePoint& e = pts[static_cast<std::size_t>(i)];
    const TailTheory& t = e.tail;
    const SampleCrossover* s = t.samples.empty() ? nullptr : &t.samples.front();
    x.mutable_data()[i] = in_eps ? e.eps : e.beta0;
    m1.mutable_data()[i] = e.mu1, m2.mutable_data()[i] = e.mu2, mu.mutable_data()[i] = e.mu;
    escapes.mutable_data()[i] = t.escapes ? (*t.escapes ? 1 : 0) : -1;
    threshold.mutable_data()[i] = t.threshold.value_or(inf);
    fraction.mutable_data()[i] = t.escape_fraction;
    expected.mutable_data()[i] = s ? s->expected_escapees : 0.0;
    tau_n.mutable_data()[i] = s && s->crossover_tau ? *s->crossover_tau : inf;
    tau_inf.mutable_data()[i] = t.crossover_tau.value_or(inf);
    band.mutable_data()[i] = e.intermediate_asymptote();
  }
  set_escape_provenance(meta, size, mu_max, mu_points);
  py::dict d;
  d[in_eps ? "eps" : "beta0"] = x;
  d["mu1"] = m1, d["mu2"] = m2, d["mu"] = mu, d["escapes"] = escapes, d["threshold"] = threshold;
  d["escape_fraction"] = fraction, d["expected_escapees"] = expected, d["crossover_tau_N"] = tau_n;
  d["crossover_tau_infinite"] = tau_inf, d["intermediate_asymptote"] = band;
  return d;
}

py::dict phase_py(const py::object& eps_in, const py::object& beta0_in, double q, bool escape, const py::object& N_in,
                  const py::object& mu_max_in, const py::object& mu_points_in) {
  // The sample size and the friction grid belong to escape=True (as --N, --mu-max, --mu-points to --escape).
  const std::pair<const char*, const py::object*> escape_only[] = {{"N", &N_in}, {"mu_max", &mu_max_in},
                                                                   {"mu_points", &mu_points_in}};
  if (!escape)
    for (const auto& [name, value] : escape_only)
      if (!value->is_none()) throw InputError(fmt::format("phase: {} is used with escape=True only", name));
  const double size = N_in.is_none() ? 1e6 : N_in.cast<double>();
  const double mu_max = mu_max_in.is_none() ? 1.2 : mu_max_in.cast<double>();
  const int mu_points = mu_points_in.is_none() ? 12 : static_cast<int>(count_arg("mu_points", mu_points_in, 1, 1000));
  const py::module_ np = py::module_::import("numpy");
  // No eps: the line of `roughcool phase`, 101 values from 0 to 1.
  const Array eps = Array::ensure(eps_in.is_none() ? np.attr("linspace")(0.0, 1.0, 101)
                                                   : np.attr("asarray")(eps_in, "float64"));
  const Array beta0 = Array::ensure(np.attr("asarray")(beta0_in, "float64"));
  if (eps.ndim() > 1 || beta0.ndim() > 1)
    throw InputError("phase: eps and beta0 are each a number or a one-dimensional array");
  if (eps.ndim() == 0 && beta0.ndim() == 0)
    throw InputError("phase: give eps or beta0 (or both) as an array of values; mu1() gives one point");
  const std::vector<double> e(eps.data(), eps.data() + eps.size()), b(beta0.data(), beta0.data() + beta0.size());
  Provenance meta = Provenance::for_command("phase");
  meta.set("vary", eps.ndim() == 1 && beta0.ndim() == 1 ? "eps and beta0" : eps.ndim() == 1 ? "eps" : "beta0");
  meta.set("q", q)
      .set("model", "mu1: fold of Eq. (23) (f = df/dx = 0); mu2: Eq. (27)")
      .set("method", "pseudo-arclength continuation in (log alpha, log mu, parameter) + Newton at each point")
      .set("tolerance", FoldOptions{}.rel_tol)
      .set("note", "at eps = 1 mu1 = mu2 = 0 (the fold has moved to x = inf)");
  py::dict d;
  if (escape) {
    if (eps.ndim() == 1 && beta0.ndim() == 1)
      throw InputError("phase: escape=True takes a line (eps or beta0 an array, the other a number), not a grid");
    const bool in_eps = eps.ndim() == 1;
    const std::vector<FoldPoint> l = [&] {
      py::gil_scoped_release release;
      return in_eps ? line(ContinuationParameter::eps, b[0], e, q) : line(ContinuationParameter::beta0, e[0], b, q);
    }();
    if (in_eps)
      meta.set("beta0", b[0]);
    else
      meta.set("eps", e[0]);
    d = escape_columns(l, in_eps, size, mu_max, mu_points, meta);
  } else if (eps.ndim() == 1 && beta0.ndim() == 1) {
    // mu1[i, j] at beta0[i], eps[j]: one continuation in eps per beta0.
    py::array_t<double> mu1({static_cast<py::ssize_t>(b.size()), static_cast<py::ssize_t>(e.size())});
    std::vector<double> m2(e.size());
    {
      py::gil_scoped_release release;
      for (std::size_t i = 0; i < b.size(); ++i) {
        const auto l = line(ContinuationParameter::eps, b[i], e, q);
        for (std::size_t j = 0; j < e.size(); ++j) mu1.mutable_data()[i * e.size() + j] = l[j].mu1;
      }
    }
    for (std::size_t j = 0; j < e.size(); ++j) m2[j] = mu2(e[j]);
    d["eps"] = eps;
    d["beta0"] = beta0;
    d["mu1"] = mu1;
    d["mu2"] = to_array(m2);
  } else {
    const bool in_eps = eps.ndim() == 1;
    const std::vector<FoldPoint> l = [&] {
      py::gil_scoped_release release;
      return in_eps ? line(ContinuationParameter::eps, b[0], e, q) : line(ContinuationParameter::beta0, e[0], b, q);
    }();
    std::vector<double> m1, m2;
    for (const auto& p : l) m1.push_back(p.mu1), m2.push_back(p.mu2);
    if (in_eps) {
      meta.set("beta0", b[0]);
      d["eps"] = eps;
    } else {
      meta.set("eps", e[0]);
      d["beta0"] = beta0;
    }
    d["mu1"] = to_array(m1);
    d["mu2"] = to_array(m2);
  }
  d["provenance"] = provenance_dict(meta);
  return d;
}

}  // namespace

constexpr const char* rates_doc = R"(Cooling rates of the homogeneous cooling state, Eq. (18), at states (T, R).

T = T_tr/T_tr(0) and R = T_rot/T_tr(0) (temperatures in units of the initial translational one), numbers or
arrays of any shape (broadcast against each other); tau = nu sqrt(T_tr(0)) t. The rates are
dT/dtau = T^{3/2} a_T(alpha) and dR/dtau = T^{3/2} a_R(alpha) with alpha = R/(q T).

method: 'closed' (the closed form, rounding-accurate in every limit; threads = 0 uses all cores for large
arrays), 'quadrature' (adaptive quadrature of the collision integral), 'montecarlo' (sampled colliding pairs with
the raw collision rule: samples pairs per state, seed, cohesion kappa of Eq. (31); adds 'std_error').

Returns a dict like `roughcool rates --json`: dT_dtau, dR_dtau, dlnT_dtau (1/tau), reduced = {a_T, a_R},
alpha, [std_error], provenance. Arrays have the broadcast shape; numbers in give floats out.)";

constexpr const char* cool_doc = R"(Cooling curve T(tau), R(tau) of the homogeneous cooling state, Eq. (18).

Starts from T0 = T(0) (> 0) and R0 = R(0) (in [0, 1e30 T0]), in units of T_tr(0); tau = nu sqrt(T_tr(0)) t.
Output times: tau (increasing, >= 0), or the log-spaced grid tau_min .. tau_max with points values (default
1e-3 .. 1e6, 61 points), not both. method: 'gsl-rk8pd' (default), 'cvode-bdf', 'cvode-adams', 'gsl-msbdf', 'rk4'
(fixed step rk4_step in ln tau). rtol: requested relative accuracy of T and R, at most 0.5 and at least the
method's floor, below which its measured error no longer follows rtol: 1e-13 for gsl-rk8pd, 1e-12 for cvode-adams,
1e-11 for gsl-msbdf, 2e-11 for cvode-bdf (a tighter rtol raises ValueError); not used by rk4. atol: per-step
tolerance on ln T and ln(R/T), 0 = derived from rtol. model: 'full' (Eq. 18), 'small-mu' (Eqs. 20-21), 'smooth' (Haff's law, R
constant), 'auto' (the cheapest whose a-priori error bound meets rtol).

Returns a dict like `roughcool cool --json`: arrays tau, T, R, R_over_T; model (the one used),
model_error_bound, fixed_point_from_tau and provenance (with steps and rhs_evals).)";

constexpr const char* ratio_doc = R"(Asymptotic ratios k = T_rot/T_tr of the homogeneous cooling state, Eq. (23).

Returns a dict like `roughcool ratio --json`: k and x (arrays, every zero x0 of f(x) with k = q (x0^2 - 1),
ascending), stability (list of 'stable', 'unstable', 'marginal'), phase ('rough': one stable k;
'intermediate': a stable and an unstable k, R(0)/T(0) above critical_ratio lets rotational energy survive;
'smooth': no zero, R/T grows without bound), critical_ratio (float or None), limit_large_x (Eq. 26), provenance.)";

constexpr const char* mu1_doc = R"(The phase boundaries mu1(eps, beta0) and mu2(eps) = sqrt((1-eps)/(1+eps)), Eq. (27).

mu1 is the friction at which f(x) of Eq. (23) first has a double zero (below it rotational energy survives for
every initial state); above mu2 f has exactly one zero. Returns a dict like `roughcool mu1 --json`: mu1, mu2,
x_fold (x at the double zero), k_fold (the ratio T_rot/T_tr there), newton_iterations, residual_f,
residual_dfdx, provenance. Dimensionless.)";

constexpr const char* phase_doc = R"(Phase diagram: mu1 and mu2 along a line or on a grid.

eps an array and beta0 a number: the line mu1(eps) at fixed beta0 (Fig. 4; eps omitted: 101 values from 0 to 1).
eps a number and beta0 an array: mu1(beta0) at fixed eps. Both arrays: mu1[i, j] at beta0[i], eps[j] and
mu2[j]. Values strictly increasing. mu < mu1: smooth phase; mu1 < mu < mu2: intermediate; mu > mu2: rough.
Returns a dict with the columns of `roughcool phase`: eps and/or beta0, mu1, mu2 (arrays), and provenance.

escape=True (a line only; `roughcool phase --escape`, docs/phase.md): the fast-spinner tail theory (tail()) at the
points of the rough phase, one row per point of the line and friction mu = mu_max j / mu_points (j = 1 ..
mu_points; defaults 1.2 and 12, mu_max in (0, 1e6], mu_points in [1, 1000]) above its mu2, then mu = inf. About
0.25 s per row. Returns arrays with the columns of that command: eps or beta0, mu1, mu2, mu, escapes (1: a spin
above the threshold escapes, 0: none does, -1: undefined), threshold (bulk rms spins; inf: no escape),
escape_fraction, expected_escapees (N times it; N in [1, 1e15], default 1e6), crossover_tau_N (tau at which a
typical sample of N overtakes its bulk; inf: none), crossover_tau_infinite (infinite sample), intermediate_asymptote
(True where crossover_tau_N is finite: there the rough phase is only an intermediate asymptote), provenance.)";

void bind_theory(py::module_& m) {
  m.def("rates", &rates, py::arg("T"), py::arg("R"), py::kw_only(), ROUGHCOOL_MATERIAL_ARGS,
        py::arg("method") = "closed", py::arg("samples") = 1'000'000, py::arg("seed") = 1, py::arg("kappa") = 0.0,
        py::arg("threads") = 0, rates_doc);
  m.def("cool", &cool_py, py::kw_only(), ROUGHCOOL_COOL_ARGS, cool_doc);
  m.def("_cool_seconds", &cool_seconds, py::arg("repeats"), py::kw_only(), ROUGHCOOL_COOL_ARGS,
        "Wall seconds of each of `repeats` cool() calls with these arguments, timed inside C++ (for benchmarks).");
  m.def("_rates_seconds", &rates_seconds, py::arg("T"), py::arg("R"), py::arg("repeats"), py::kw_only(),
        ROUGHCOOL_MATERIAL_ARGS,
        "(wall, processor) seconds of each of `repeats` closed-form rate evaluations at the states, one thread, "
        "into buffers written before, timed inside C++ (for benchmarks).");
  m.def("ratio", &ratio_py, py::kw_only(), ROUGHCOOL_MATERIAL_ARGS, ratio_doc);
  m.def("mu1", &mu1_py, py::kw_only(), py::arg("eps") = Material{}.eps, py::arg("beta0") = Material{}.beta0,
        py::arg("q") = Material{}.q, mu1_doc);
  m.def("phase", &phase_py, py::kw_only(), py::arg("eps") = py::none(), py::arg("beta0") = Material{}.beta0,
        py::arg("q") = Material{}.q, py::arg("escape") = false, py::arg("N") = py::none(),
        py::arg("mu_max") = py::none(), py::arg("mu_points") = py::none(), phase_doc);
}

}  // namespace roughcool::python
