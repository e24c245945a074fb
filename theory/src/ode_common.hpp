#pragma once
// What the integrator families (ode_rk4.cpp, ode_cvode.cpp, ode_gsl.cpp) share: the context the C callbacks see,
// the observer that may stop a call, and the per-thread workspace cache. Private to the theory library.
#include <fmt/format.h>

#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "roughcool/theory/integrators.hpp"

namespace roughcool::detail {

bool all_finite(const double* v, std::size_t n);
std::string format_state(const double* y, std::size_t n);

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

extern thread_local bool caching_enabled;
extern thread_local bool cvode_tstop_at_outputs;

// An observer that may end the call early: returns true to stop after this output.
using Emit = std::function<bool(double t, std::span<const double> y)>;

// Emits y0 if the first output time is t0 itself (no solver can "step" a zero distance); returns the first index
// still to be integrated to (t_out.size() when the observer stopped the call there).
inline std::size_t emit_initial(double t0, std::span<const double> y0, std::span<const double> t_out, const Emit& emit) {
  if (t_out[0] == t0) return emit(t_out[0], y0) ? t_out.size() : 1;
  return 0;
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

// One family each; integrate_until() validates and dispatches.
OdeStats integrate_rk4(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                       const OdeOptions& o, const Emit& emit);
OdeStats integrate_cvode(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                         const OdeOptions& o, const Emit& emit);
OdeStats integrate_gsl(const OdeProblem& p, double t0, std::span<const double> y0, std::span<const double> t_out,
                       const OdeOptions& o, const Emit& emit);
/// Frees this thread's cached workspaces of a family (set_workspace_caching(false)).
void clear_cvode_workspaces();
void clear_gsl_workspaces();

}  // namespace roughcool::detail
