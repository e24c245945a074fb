// One integrate() over CVODE, GSL odeiv2 and a hand-written RK4. The C libraries report through return codes and
// error handlers; everything here turns those into SolverFailure with the library's own text, and makes sure a
// non-finite rhs value never reaches the caller. See docs/integrators.md.
#include "roughcool/theory/integrators.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include "roughcool/theory/error.hpp"

namespace roughcool {

std::string_view to_string(OdeMethod m) {
  switch (m) {
    case OdeMethod::cvode_bdf: return "cvode-bdf";
    case OdeMethod::cvode_adams: return "cvode-adams";
    case OdeMethod::gsl_rk8pd: return "gsl-rk8pd";
    case OdeMethod::gsl_msbdf: return "gsl-msbdf";
    case OdeMethod::rk4: return "rk4";
  }
  return "unknown";
}

std::optional<OdeMethod> parse_ode_method(std::string_view name) {
  for (OdeMethod m : all_ode_methods)
    if (to_string(m) == name) return m;
  return std::nullopt;
}

void validate(const OdeOptions& o) {
  // Written as !(in range) so that NaN is rejected too.
  if (!(o.rtol > 0 && o.rtol < 1)) throw InvalidParameter("rtol", "(0, 1)", o.rtol);
  if (!(o.atol >= 0 && std::isfinite(o.atol))) throw InvalidParameter("atol", "[0, inf)", o.atol);
  if (!(o.max_steps >= 1)) throw InvalidParameter("max_steps", "[1, inf)", static_cast<double>(o.max_steps));
  if (!(o.fixed_step > 0 && std::isfinite(o.fixed_step)))
    throw InvalidParameter("fixed_step", "(0, inf)", o.fixed_step);
  if (!(o.initial_step >= 0 && std::isfinite(o.initial_step)))
    throw InvalidParameter("initial_step", "0 (method's choice) or (0, inf)", o.initial_step);
}

namespace detail {
namespace {

bool all_finite(const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

std::string format_state(const double* y, std::size_t n) {
  std::string s = "(";
  for (std::size_t i = 0; i < n; ++i) s += fmt::format("{}{:.6g}", i ? ", " : "", y[i]);
  return s + ")";
}

void validate_call(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                   const OdeOptions& o) {
  validate(o);
  if (p.dim == 0) throw InvalidParameter("dim", "[1, inf)", 0.0);
  if (!p.rhs) throw InvalidParameter("rhs", "a callable", "empty std::function");
  if (y0.size() != p.dim)
    throw InvalidParameter("y0.size()", fmt::format("{} (= dim)", p.dim), static_cast<double>(y0.size()));
  if (!std::isfinite(t0)) throw InvalidParameter("t0", "finite", t0);
  for (std::size_t i = 0; i < y0.size(); ++i)
    if (!std::isfinite(y0[i])) throw InvalidParameter(fmt::format("y0[{}]", i), "finite", y0[i]);
  if (t_out.empty()) throw InvalidParameter("t_out.size()", "[1, inf)", 0.0);
  for (std::size_t i = 0; i < t_out.size(); ++i) {
    if (!std::isfinite(t_out[i])) throw InvalidParameter(fmt::format("t_out[{}]", i), "finite", t_out[i]);
    if (i == 0 && !(t_out[0] >= t0)) throw InvalidParameter("t_out[0]", fmt::format("[t0, inf) = [{}, inf)", t0), t_out[0]);
    if (i > 0 && !(t_out[i] > t_out[i - 1]))
      throw InvalidParameter(fmt::format("t_out[{}]", i), fmt::format("> t_out[{}] = {} (strictly increasing)", i - 1, t_out[i - 1]), t_out[i]);
  }
}

// State shared with the C callbacks of one call. Exceptions must not cross the C frames, so a throwing rhs is
// recorded here and rethrown after the library has returned.
struct CallContext {
  const OdeProblem* problem = nullptr;
  std::exception_ptr user_exception;
  static constexpr int max_nonfinite_retries = 50;
  bool nonfinite_seen = false;  // the rhs produced NaN/inf at least once (the solver may still have recovered)
  int nonfinite_count = 0;
  double nonfinite_t = 0;
  std::string nonfinite_state;
  long rhs_evals = 0, jac_evals = 0;

  // Calls the user's rhs; returns 0 on success, 1 for a non-finite result, -1 if the rhs threw.
  int rhs(double t, const double* y, double* dydt) {
    if (user_exception) return -1;  // already failed: do not call user code again while the solver unwinds
    ++rhs_evals;
    const std::size_t n = problem->dim;
    try {
      problem->rhs(t, std::span<const double>(y, n), std::span<double>(dydt, n));
    } catch (...) {
      user_exception = std::current_exception();
      return -1;
    }
    if (!all_finite(dydt, n)) {
      nonfinite_seen = true;
      ++nonfinite_count;
      nonfinite_t = t;
      nonfinite_state = format_state(y, n);
      // A trial step that left the rhs's domain (e.g. y < 0 in y^{3/2}) is retried with a smaller step. But an rhs
      // that is NaN beyond some t makes the step-size control creep towards that t forever (millions of steps),
      // so after a few such retries the call fails.
      return nonfinite_count > max_nonfinite_retries ? -1 : 1;
    }
    return 0;
  }

  // Row-major Jacobian into `dfdy` (dim*dim); same return convention as rhs().
  int jacobian(double t, const double* y, double* dfdy) {
    if (user_exception) return -1;
    ++jac_evals;
    const std::size_t n = problem->dim;
    try {
      problem->jacobian(t, std::span<const double>(y, n), std::span<double>(dfdy, n * n));
    } catch (...) {
      user_exception = std::current_exception();
      return -1;
    }
    return all_finite(dfdy, n * n) ? 0 : 1;
  }

  std::string nonfinite_note() const {
    if (!nonfinite_seen) return {};
    return fmt::format("; the rhs returned NaN/inf {} times (last at t = {:.10g}, y = {}){}", nonfinite_count,
                       nonfinite_t, nonfinite_state,
                       nonfinite_count > max_nonfinite_retries ? ", giving up after that many step reductions" : "");
  }

  void rethrow_user_exception() const {
    if (user_exception) std::rethrow_exception(user_exception);
  }
};

thread_local bool caching_enabled = true;
thread_local bool cvode_tstop_at_outputs = false;

// An observer that may end the call early: returns true to stop after this output.
using Emit = std::function<bool(double t, std::span<const double> y)>;

// Emits y0 if the first output time is t0 itself (no solver can "step" a zero distance); returns the first index
// still to be integrated to (t_out.size() when the observer stopped the call there).
std::size_t emit_initial(double t0, std::span<const double> y0, std::span<const double> t_out, const Emit& emit) {
  if (t_out[0] == t0) return emit(t_out[0], y0) ? t_out.size() : 1;
  return 0;
}

// ---------------------------------------------------------------------------------------------------------------
// Hand-written classical RK4 (Kutta 1901): the baseline the library methods are measured against.
// Each output interval [a, b] is divided into n = ceil((b - a) / h) equal steps, so every output time is landed on
// exactly and the step never exceeds fixed_step (a short last step would waste a full rhs evaluation set).
OdeStats integrate_rk4(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                       const OdeOptions& o, const Emit& emit) {
  const std::size_t n = p.dim;
  std::vector<double> work(6 * n);
  double* y = work.data();
  double* k1 = y + n;
  double* k2 = k1 + n;
  double* k3 = k2 + n;
  double* k4 = k3 + n;
  double* tmp = k4 + n;
  std::copy(y0.begin(), y0.end(), y);
  CallContext ctx;
  ctx.problem = &p;
  OdeStats st;

  auto eval = [&](double t, const double* yy, double* f) {
    const int r = ctx.rhs(t, yy, f);
    ctx.rethrow_user_exception();
    if (r != 0)
      throw SolverFailure(fmt::format("rk4: the rhs returned NaN/inf at t = {:.10g}, y = {} after {} steps of size "
                                      "<= {} (if the rhs is finite there, the step is beyond the stability limit)",
                                      t, ctx.nonfinite_state, st.steps, o.fixed_step));
  };

  double t = t0;
  for (std::size_t i = emit_initial(t0, y0, t_out, emit); i < t_out.size(); ++i) {
    const double a = t, b = t_out[i];
    // The 1e-12 slack keeps an interval that is an exact multiple of h (up to rounding) at that multiple.
    const double ratio = (b - a) / o.fixed_step;
    const double n_steps_d = std::max(1.0, std::ceil(ratio * (1 - 1e-12)));
    if (n_steps_d > static_cast<double>(o.max_steps - st.steps))
      throw SolverFailure(fmt::format("rk4: max_steps = {} is too small to reach t = {} with fixed_step = {}",
                                      o.max_steps, b, o.fixed_step));
    const long n_steps = static_cast<long>(n_steps_d);
    const double h = (b - a) / static_cast<double>(n_steps);
    for (long k = 0; k < n_steps; ++k) {
      const double tk = (k == 0) ? a : a + static_cast<double>(k) * h;
      eval(tk, y, k1);
      for (std::size_t j = 0; j < n; ++j) tmp[j] = y[j] + 0.5 * h * k1[j];
      eval(tk + 0.5 * h, tmp, k2);
      for (std::size_t j = 0; j < n; ++j) tmp[j] = y[j] + 0.5 * h * k2[j];
      eval(tk + 0.5 * h, tmp, k3);
      for (std::size_t j = 0; j < n; ++j) tmp[j] = y[j] + h * k3[j];
      eval(tk + h, tmp, k4);
      for (std::size_t j = 0; j < n; ++j) y[j] += h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
      ++st.steps;
      if (!all_finite(y, n))
        throw SolverFailure(fmt::format("rk4: the solution became NaN/inf at t = {:.10g} after {} steps of size {} "
                                        "(the fixed step is beyond the stability limit of the problem)",
                                        tk + h, st.steps, h));
    }
    t = b;
    if (emit(b, std::span<const double>(y, n))) break;
  }
  st.rhs_evals = ctx.rhs_evals;
  return st;
}

// ---------------------------------------------------------------------------------------------------------------
// SUNDIALS CVODE. One workspace per (method, dim) and thread holds the SUNContext, vector, matrix, solvers and the
// CVODE memory; a call only re-initialises it (CVodeReInit), which keeps the per-call cost to a few microseconds
// (measured in docs/bench/integrators.md).
struct CvodeWorkspace {
  OdeMethod method;
  std::size_t dim;
  SUNContext sunctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  std::vector<double> jac_row_major;
  CallContext* call = nullptr;
  std::string last_message;

  CvodeWorkspace(OdeMethod m, std::size_t n);
  ~CvodeWorkspace() { release(); }
  void release() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (sunctx) SUNContext_Free(&sunctx);
    mem = nullptr, LS = nullptr, A = nullptr, y = nullptr, sunctx = nullptr;
  }
  void setup(OdeMethod m, std::size_t n);
  CvodeWorkspace(const CvodeWorkspace&) = delete;
  CvodeWorkspace& operator=(const CvodeWorkspace&) = delete;
};

int cvode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* ws = static_cast<CvodeWorkspace*>(user_data);
  // CVODE convention: > 0 recoverable (it retries with a smaller step), < 0 fatal.
  return ws->call->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

int cvode_jac(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user_data, N_Vector, N_Vector,
              N_Vector) {
  auto* ws = static_cast<CvodeWorkspace*>(user_data);
  const int r = ws->call->jacobian(t, N_VGetArrayPointer(y), ws->jac_row_major.data());
  if (r != 0) return r;
  const std::size_t n = ws->dim;
  sunrealtype* col_major = SUNDenseMatrix_Data(J);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) col_major[j * n + i] = ws->jac_row_major[i * n + j];
  return 0;
}

// CVODE's messages go here instead of stderr; warnings (e.g. "t + h = t") are not failures and are dropped.
void cvode_error_handler(int error_code, const char* module, const char* function, char* msg, void* eh_data) {
  if (error_code == CV_WARNING) return;
  auto* ws = static_cast<CvodeWorkspace*>(eh_data);
  ws->last_message = fmt::format("{}/{}: {}", module ? module : "", function ? function : "", msg ? msg : "");
}

// CVodeGetReturnFlagName returns a malloc'ed string the caller must free.
std::string cvode_flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : fmt::format("flag {}", flag);
  std::free(name);
  return s;
}

void cvode_check(int flag, const char* what, CvodeWorkspace* ws = nullptr) {
  if (flag >= 0) return;
  throw SolverFailure(fmt::format("CVODE setup: {} failed with {}{}{}", what, cvode_flag_name(flag),
                                  ws && !ws->last_message.empty() ? ": " : "", ws ? ws->last_message : ""));
}

CvodeWorkspace::CvodeWorkspace(OdeMethod m, std::size_t n) : method(m), dim(n), jac_row_major(n * n) {
  try {
    setup(m, n);
  } catch (...) {
    release();  // a throwing constructor runs no destructor
    throw;
  }
}

void CvodeWorkspace::setup(OdeMethod m, std::size_t n) {
  if (SUNContext_Create(nullptr, &sunctx) != 0) throw SolverFailure("CVODE setup: SUNContext_Create failed");
  y = N_VNew_Serial(static_cast<sunindextype>(n), sunctx);
  if (!y) throw SolverFailure("CVODE setup: N_VNew_Serial failed");
  N_VConst(0.0, y);
  mem = CVodeCreate(m == OdeMethod::cvode_bdf ? CV_BDF : CV_ADAMS, sunctx);
  if (!mem) throw SolverFailure("CVODE setup: CVodeCreate failed");
  cvode_check(CVodeSetErrHandlerFn(mem, cvode_error_handler, this), "CVodeSetErrHandlerFn");
  cvode_check(CVodeInit(mem, cvode_rhs, 0.0, y), "CVodeInit", this);
  cvode_check(CVodeSetUserData(mem, this), "CVodeSetUserData", this);
  // Newton iteration with a dense LU for both methods (the systems here are tiny). For Adams the classical choice
  // is fixed-point iteration, but SUNDIALS 6.4.1's SUNNonlinSol_FixedPoint does not stop on an unrecoverable rhs
  // failure (negative return): a throwing or persistently non-finite rhs made CVODE step on until max_steps (10^7
  // steps, 40 s) instead of failing at once. Newton propagates the failure; its cost at dim 2 is negligible.
  A = SUNDenseMatrix(static_cast<sunindextype>(n), static_cast<sunindextype>(n), sunctx);
  LS = SUNLinSol_Dense(y, A, sunctx);
  if (!A || !LS) throw SolverFailure("CVODE setup: dense matrix/linear solver allocation failed");
  cvode_check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver", this);
}

// Binds a call's context to a workspace for the duration of the call, also when it throws.
template <class Workspace>
struct CallBinding {
  Workspace& ws;
  CallBinding(Workspace& w, CallContext& c) : ws(w) { ws.call = &c; }
  ~CallBinding() { ws.call = nullptr; }
  CallBinding(const CallBinding&) = delete;
  CallBinding& operator=(const CallBinding&) = delete;
};

template <class Workspace>
struct WorkspaceCache {
  std::vector<std::unique_ptr<Workspace>> items;
  Workspace& get(OdeMethod m, std::size_t n, std::unique_ptr<Workspace>& uncached) {
    if (!caching_enabled) {
      uncached = std::make_unique<Workspace>(m, n);
      return *uncached;
    }
    // A workspace in use (call != nullptr: integrate() called from inside an rhs or observer) is skipped.
    for (auto& w : items)
      if (w->method == m && w->dim == n && w->call == nullptr) return *w;
    items.push_back(std::make_unique<Workspace>(m, n));
    return *items.back();
  }
};

thread_local WorkspaceCache<CvodeWorkspace> cvode_cache;

OdeStats integrate_cvode(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                         const OdeOptions& o, const Emit& emit) {
  std::unique_ptr<CvodeWorkspace> uncached;
  CvodeWorkspace& ws = cvode_cache.get(o.method, p.dim, uncached);
  CallContext call;
  call.problem = &p;
  const CallBinding binding(ws, call);
  ws.last_message.clear();
  void* mem = ws.mem;
  const std::size_t n = p.dim;
  double* y = N_VGetArrayPointer(ws.y);
  std::copy(y0.begin(), y0.end(), y);

  cvode_check(CVodeReInit(mem, t0, ws.y), "CVodeReInit", &ws);
  cvode_check(CVodeSStolerances(mem, o.rtol, o.atol), "CVodeSStolerances", &ws);
  cvode_check(CVodeSetInitStep(mem, o.initial_step), "CVodeSetInitStep", &ws);
  // The last output time is a hard stop: CVODE never evaluates the rhs beyond the requested interval (the caller's
  // model may not be defined there). Intermediate outputs are interpolated (see below).
  cvode_check(CVodeSetStopTime(mem, t_out.back()), "CVodeSetStopTime", &ws);
  cvode_check(CVodeSetJacFn(mem, p.jacobian ? cvode_jac : nullptr), "CVodeSetJacFn", &ws);

  long steps_done = 0;
  auto fail = [&](int flag, double t_reached) {
    call.rethrow_user_exception();
    throw SolverFailure(fmt::format("{}: {} at t = {:.10g}: {}{}", to_string(o.method), cvode_flag_name(flag),
                                    t_reached, ws.last_message, call.nonfinite_note()));
  };
  for (std::size_t i = emit_initial(t0, y0, t_out, emit); i < t_out.size(); ++i) {
    // CVODE's max_steps counts per CVode() call; ours is the budget of the whole integration. With the budget
    // spent, an output CVODE has already stepped past can still be interpolated; anything else fails.
    if (steps_done >= o.max_steps) {
      sunrealtype t_cur = t0;
      CVodeGetCurrentTime(mem, &t_cur);
      if (t_out[i] > t_cur)
        throw SolverFailure(fmt::format("{}: max_steps = {} exceeded before t = {:.10g} (reached t = {:.10g})",
                                        to_string(o.method), o.max_steps, t_out[i], t_cur));
    }
    cvode_check(CVodeSetMaxNumSteps(mem, std::max(1L, o.max_steps - steps_done)), "CVodeSetMaxNumSteps", &ws);
    if (cvode_tstop_at_outputs) cvode_check(CVodeSetStopTime(mem, t_out[i]), "CVodeSetStopTime", &ws);
    sunrealtype t_reached = t0;
    // CV_NORMAL: CVODE steps past t_out[i] (but never past tstop) and evaluates its Nordsieck interpolant at exactly
    // t_out[i]. The interpolant has the order of the current step, so its error is of the size of the local error
    // the tolerances control; forcing a step end at every output (tstop per output) would cost extra steps.
    const int flag = CVode(mem, t_out[i], ws.y, &t_reached, CV_NORMAL);
    if (flag < 0) fail(flag, t_reached);
    long nst = 0;
    CVodeGetNumSteps(mem, &nst);
    steps_done = nst;
    if (!all_finite(y, n))
      throw SolverFailure(fmt::format("{}: the solution became NaN/inf at t = {:.10g}{}", to_string(o.method),
                                      t_out[i], call.nonfinite_note()));
    if (emit(t_out[i], std::span<const double>(y, n))) break;
  }

  OdeStats st;
  long nfe = 0, nfe_ls = 0, nje = 0, netf = 0, ncfn = 0;
  CVodeGetNumSteps(mem, &st.steps);
  CVodeGetNumRhsEvals(mem, &nfe);
  CVodeGetNumErrTestFails(mem, &netf);
  CVodeGetNumNonlinSolvConvFails(mem, &ncfn);
  CVodeGetNumLinRhsEvals(mem, &nfe_ls);  // rhs calls of the difference-quotient Jacobian
  CVodeGetNumJacEvals(mem, &nje);
  st.rhs_evals = nfe + nfe_ls;
  st.jac_evals = nje;
  st.failed_steps = netf + ncfn;
  return st;
}

// ---------------------------------------------------------------------------------------------------------------
// GSL odeiv2 through its driver, which integrates to each t_out[i] exactly (the last step is shortened to land on
// it). GSL reports some failures through its global error handler, which by default aborts; during a call we
// install one that records the message (restored afterwards).
thread_local std::string gsl_last_message;

void gsl_recording_handler(const char* reason, const char* file, int line, int gsl_errno) {
  gsl_last_message = fmt::format("{} ({}, {}:{})", reason ? reason : "", gsl_strerror(gsl_errno), file ? file : "", line);
}

// The handler is process-global: the first active scope (over all threads) installs the recorder, the last one
// restores the previous handler, so concurrent calls from several threads do not undo each other.
struct GslHandlerScope {
  static inline std::mutex mutex;
  static inline int active = 0;
  static inline gsl_error_handler_t* previous = nullptr;
  GslHandlerScope() {
    gsl_last_message.clear();
    const std::lock_guard lock(mutex);
    if (active++ == 0) previous = gsl_set_error_handler(&gsl_recording_handler);
  }
  ~GslHandlerScope() {
    const std::lock_guard lock(mutex);
    if (--active == 0) gsl_set_error_handler(previous);
  }
  GslHandlerScope(const GslHandlerScope&) = delete;
  GslHandlerScope& operator=(const GslHandlerScope&) = delete;
};

struct GslWorkspace {
  OdeMethod method;
  std::size_t dim;
  gsl_odeiv2_system sys{};  // the driver keeps a pointer to it: the workspace must not move (held by unique_ptr)
  gsl_odeiv2_driver* driver = nullptr;
  CallContext* call = nullptr;
  std::vector<double> y, f0, f1, ytmp;  // state and finite-difference scratch
  double fd_atol = 0;                   // atol of the current call, scales the finite-difference increments

  GslWorkspace(OdeMethod m, std::size_t n);
  ~GslWorkspace() {
    if (driver) gsl_odeiv2_driver_free(driver);
  }
  GslWorkspace(const GslWorkspace&) = delete;
  GslWorkspace& operator=(const GslWorkspace&) = delete;
};

// GSL convention: GSL_EBADFUNC aborts the integration at once; any other non-success makes the stepper retry with a
// smaller step (like CVODE's recoverable error).
int gsl_rhs(double t, const double y[], double dydt[], void* params) {
  auto* ws = static_cast<GslWorkspace*>(params);
  const int r = ws->call->rhs(t, y, dydt);
  return r == 0 ? GSL_SUCCESS : (r < 0 ? GSL_EBADFUNC : GSL_FAILURE);
}

// msbdf needs df/dy; it never reads dfdt (GSL 2.7 msbdf.c, msbdf_update uses only dfdy), so dfdt is set to 0.
int gsl_jac(double t, const double y[], double* dfdy, double dfdt[], void* params) {
  auto* ws = static_cast<GslWorkspace*>(params);
  const std::size_t n = ws->dim;
  std::fill(dfdt, dfdt + n, 0.0);
  CallContext& call = *ws->call;
  if (call.problem->jacobian) {
    const int r = call.jacobian(t, y, dfdy);
    return r == 0 ? GSL_SUCCESS : (r < 0 ? GSL_EBADFUNC : GSL_FAILURE);
  }
  // Forward differences, column j: increment sqrt(eps) relative to |y_j|, floored at sqrt(eps) * max(atol, ...) so
  // tiny components (a temperature cooled by many decades) still get a representable, non-zero increment.
  ++call.jac_evals;
  const double sqrt_eps = std::sqrt(std::numeric_limits<double>::epsilon());
  double* f0 = ws->f0.data();
  double* f1 = ws->f1.data();
  double* yt = ws->ytmp.data();
  int r = call.rhs(t, y, f0);
  if (r != 0) return r < 0 ? GSL_EBADFUNC : GSL_FAILURE;
  std::copy(y, y + n, yt);
  for (std::size_t j = 0; j < n; ++j) {
    double scale = std::max(std::abs(y[j]), ws->fd_atol);
    if (scale == 0) scale = 1;
    const double h = sqrt_eps * scale;
    yt[j] = y[j] + h;
    const double dy = yt[j] - y[j];  // the increment actually represented
    r = call.rhs(t, yt, f1);
    yt[j] = y[j];
    if (r != 0) return r < 0 ? GSL_EBADFUNC : GSL_FAILURE;
    for (std::size_t i = 0; i < n; ++i) dfdy[i * n + j] = (f1[i] - f0[i]) / dy;
  }
  return GSL_SUCCESS;
}

GslWorkspace::GslWorkspace(OdeMethod m, std::size_t n) : method(m), dim(n), y(n), f0(n), f1(n), ytmp(n) {
  sys = gsl_odeiv2_system{gsl_rhs, gsl_jac, n, this};
  const gsl_odeiv2_step_type* type = (m == OdeMethod::gsl_msbdf) ? gsl_odeiv2_step_msbdf : gsl_odeiv2_step_rk8pd;
  // Tolerances and first step are reset per call.
  GslHandlerScope scope;
  driver = gsl_odeiv2_driver_alloc_y_new(&sys, type, 1e-6, 1e-10, 1e-10);
  if (!driver) throw SolverFailure(fmt::format("GSL setup: gsl_odeiv2_driver_alloc_y_new failed: {}", gsl_last_message));
}

thread_local WorkspaceCache<GslWorkspace> gsl_cache;

// Starting step when the caller leaves it to us (GSL has no automatic one): h = 0.01 |y0|_w / |f(t0, y0)|_w in the
// error-weight norm w_i = atol + rtol |y0_i| (Hairer, Norsett & Wanner, Solving ODEs I, Sec. II.4), capped by the
// first output interval. The controller corrects it within a few steps either way.
double starting_step(const double* y0, const double* f0, std::size_t n, const OdeOptions& o, double span_first) {
  double d0 = 0, d1 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = o.atol + o.rtol * std::abs(y0[i]);
    const double wi = w > 0 ? w : o.rtol;
    d0 = std::max(d0, std::abs(y0[i]) / wi);
    d1 = std::max(d1, std::abs(f0[i]) / wi);
  }
  double h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 * span_first : 0.01 * d0 / d1;
  return std::min(h, span_first);
}

OdeStats integrate_gsl(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                       const OdeOptions& o, const Emit& emit) {
  GslHandlerScope scope;
  std::unique_ptr<GslWorkspace> uncached;
  GslWorkspace& ws = gsl_cache.get(o.method, p.dim, uncached);
  CallContext call;
  call.problem = &p;
  const CallBinding binding(ws, call);
  ws.fd_atol = o.atol;
  const std::size_t n = p.dim;
  double* y = ws.y.data();
  std::copy(y0.begin(), y0.end(), y);
  gsl_odeiv2_driver* d = ws.driver;

  auto fail = [&](const std::string& what, double t) {
    call.rethrow_user_exception();
    throw SolverFailure(fmt::format("{}: {} at t = {:.10g}{}{}{}", to_string(o.method), what, t,
                                    gsl_last_message.empty() ? "" : ": ", gsl_last_message, call.nonfinite_note()));
  };

  const std::size_t first = emit_initial(t0, y0, t_out, emit);
  if (first < t_out.size()) {
    double h0 = o.initial_step;
    if (h0 == 0) {
      if (call.rhs(t0, y, ws.f0.data()) != 0) fail("the rhs failed at the initial point", t0);
      h0 = starting_step(y, ws.f0.data(), n, o, t_out[first] - t0);
    }
    // Same error measure as CVODE: D_i = atol + rtol |y_i| (a_y = 1, a_dydt = 0).
    if (gsl_odeiv2_control_init(d->c, o.atol, o.rtol, 1.0, 0.0) != GSL_SUCCESS) fail("control init failed", t0);
    gsl_odeiv2_driver_reset(d);  // forget the previous call's stepper history and step counts
    gsl_odeiv2_driver_reset_hstart(d, h0);
  }
  double t = t0;
  long accepted = 0;
  for (std::size_t i = first; i < t_out.size(); ++i) {
    // The driver's step limit and counter d->n apply per driver_apply call; ours is the budget of the whole call.
    // GSL 2.7's driver tests n > nmax before counting the step, so it allows nmax + 1 steps (and nmax = 0 means
    // no limit): the limit given is the remaining budget, and the exact check is ours, after the call.
    const auto exceeded = [&] {
      fail(fmt::format("max_steps = {} exceeded ({})", o.max_steps, gsl_strerror(GSL_EMAXITER)), t);
    };
    if (accepted >= o.max_steps) exceeded();
    gsl_odeiv2_driver_set_nmax(d, static_cast<unsigned long>(o.max_steps - accepted));
    const int status = gsl_odeiv2_driver_apply(d, &t, t_out[i], y);
    accepted += static_cast<long>(d->n);
    if (status == GSL_SUCCESS && accepted > o.max_steps) exceeded();
    if (status != GSL_SUCCESS) {
      if (status == GSL_EMAXITER)
        fail(fmt::format("max_steps = {} exceeded ({})", o.max_steps, gsl_strerror(status)), t);
      fail(gsl_strerror(status), t);
    }
    if (!all_finite(y, n))
      fail("the solution became NaN/inf", t);
    if (emit(t_out[i], std::span<const double>(y, n))) break;
  }
  OdeStats st;
  st.steps = accepted;
  if (first < t_out.size()) st.failed_steps = static_cast<long>(d->e->failed_steps);
  st.rhs_evals = call.rhs_evals;
  st.jac_evals = call.jac_evals;
  return st;
}

int fixed_step_rhs(double t, const double y[], double dydt[], void* params) {
  return static_cast<CallContext*>(params)->rhs(t, y, dydt) == 0 ? GSL_SUCCESS : GSL_EBADFUNC;
}

}  // namespace

void set_workspace_caching(bool on) {
  caching_enabled = on;
  if (!on) {
    cvode_cache.items.clear();
    gsl_cache.items.clear();
  }
}

void set_cvode_tstop_at_outputs(bool on) { cvode_tstop_at_outputs = on; }

std::vector<double> gsl_rk8pd_fixed_steps(const OdeProblem& p, double t0, std::span<const double> y0, double t1,
                                          long n_steps) {
  if (n_steps < 1) throw InvalidParameter("n_steps", "[1, inf)", static_cast<double>(n_steps));
  GslHandlerScope scope;
  CallContext call;
  call.problem = &p;
  // A bare stepper (no driver, no control): exactly n_steps steps of size (t1 - t0) / n_steps.
  gsl_odeiv2_system sys{fixed_step_rhs, nullptr, p.dim, &call};
  std::unique_ptr<gsl_odeiv2_step, void (*)(gsl_odeiv2_step*)> step(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, p.dim),
                                                                     gsl_odeiv2_step_free);
  std::vector<double> y(y0.begin(), y0.end()), yerr(p.dim);
  const double h = (t1 - t0) / static_cast<double>(n_steps);
  for (long k = 0; k < n_steps; ++k) {
    const double t = t0 + static_cast<double>(k) * h;
    if (gsl_odeiv2_step_apply(step.get(), t, h, y.data(), yerr.data(), nullptr, nullptr, &sys) != GSL_SUCCESS) {
      call.rethrow_user_exception();
      throw SolverFailure(fmt::format("gsl-rk8pd fixed step failed at t = {}{}", t, call.nonfinite_note()));
    }
  }
  return y;
}

}  // namespace detail

OdeStats integrate_until(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                         const OdeOptions& o, const OdeObserver& observer, const OdeStopCondition& stop) {
  detail::validate_call(p, t0, y0, t_out, o);
  const detail::Emit emit = [&](double t, std::span<const double> y) {
    if (observer) observer(t, y);
    return stop && stop(t, y);
  };
  switch (o.method) {
    case OdeMethod::cvode_bdf:
    case OdeMethod::cvode_adams: return detail::integrate_cvode(p, t0, y0, t_out, o, emit);
    case OdeMethod::gsl_rk8pd:
    case OdeMethod::gsl_msbdf: return detail::integrate_gsl(p, t0, y0, t_out, o, emit);
    case OdeMethod::rk4: return detail::integrate_rk4(p, t0, y0, t_out, o, emit);
  }
  throw InvalidParameter("method", "one of all_ode_methods", static_cast<double>(static_cast<int>(o.method)));
}

OdeStats integrate(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                   const OdeOptions& o, const OdeObserver& observer) {
  return integrate_until(p, t0, y0, t_out, o, observer, {});
}

}  // namespace roughcool
