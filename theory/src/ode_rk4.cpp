// The hand-written classical RK4 with a fixed step: the baseline the library methods are measured against.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ode_common.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::detail {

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

}  // namespace roughcool::detail
