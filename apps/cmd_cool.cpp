// roughcool cool: T(tau) and R(tau) of the homogeneous cooling state, Eq. (18) (or a cheaper model).
#include <fmt/format.h>

#include <chrono>
#include <iostream>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "plot_output.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {
namespace {

struct CoolArgs : CommandArgs {
  MaterialOptions material;
  OutputOptions output;
  double T0 = 1.0, R0 = 0.0;
  std::vector<double> tau;
  TimeGridOptions grid;
  CoolingOptions cooling;
  PlotOptions plot;
  bool rtol_given = false;
};

struct CoolResult {
  TableResult output;
  Material material;
  CoolingResult cooling;
  double seconds = 0;  ///< wall time of the integration
};

CoolResult run_cool(const CoolArgs& a) {
  const Material m = a.material.get();
  a.plot.check();
  // T0, R0, the tolerances and the times are checked by the library (cool, log_spaced), once.
  const CoolingOptions& o = a.cooling;
  // rk4 takes fixed steps: a tolerance would not be met, so asking for one is refused rather than ignored.
  if (a.rtol_given && o.method == OdeMethod::rk4)
    throw InputError("--rtol: not used with --method rk4, whose accuracy is set by its fixed step --rk4-step");
  const std::vector<double> taus = a.tau.empty() ? a.grid.grid() : a.tau;

  const auto t0 = std::chrono::steady_clock::now();
  const CoolingResult r = [&] {
    try {
      return cool(m, a.T0, a.R0, taus, o);
    } catch (const InvalidParameter& e) {
      // Times beyond what a double can hold: on the log-spaced grid it is its last time that must come down.
      if (e.name() == "tau" && a.tau.empty()) throw as_tau_max_refusal(e, a.grid.tau_max);
      // Too early a first time: with a list of times it is the list's first.
      if (e.name() == "tau_min" && !a.tau.empty()) throw InvalidParameter("tau", e.allowed(), a.tau.front());
      throw;
    }
  }();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  CoolResult result{{{{"tau", "T", "R", "R_over_T"}, {}}, cooling_provenance(m, a.T0, a.R0, o, r)}, m, r, seconds};
  for (const auto& p : r.points) result.output.table.rows.push_back({p.tau, p.T, p.R, p.R / p.T});
  return result;
}

compare::Plot cool_plot(const CoolResult& result) {
  using namespace compare;
  const Material& m = result.material;
  Plot p;
  p.title = fmt::format("Homogeneous cooling state, Eq. (18), model {}: eps = {}, mu = {}, beta0 = {}",
                        enum_name(result.cooling.model), m.eps, m.mu, m.beta0);
  p.provenance = result.output.meta;
  p.data = {plot_data(result.output.table)};
  Panel energies{"translational and rotational temperature", "tau", "T, R", AxisScale::automatic,
                 AxisScale::automatic};
  energies.key = "bottom left";
  energies.curves = {{0, 1, 2, 0, CurveStyle::lines, "T", 1}, {0, 1, 3, 0, CurveStyle::lines, "R", 2, 2}};
  Panel ratio{"ratio of the temperatures", "tau", "R/T", AxisScale::automatic, AxisScale::automatic};
  ratio.key = "bottom right";
  ratio.curves = {{0, 1, 4, 0, CurveStyle::lines, "R/T", 3}};
  p.panels = {energies, ratio};
  return p;
}

void write_cool(const CoolResult& result, const CoolArgs& a) {
  write_table_result(result.output, a);
  a.plot.draw(cool_plot(result));
  if (!a.output.out_file.empty()) {
    const Material& m = result.material;
    const CoolingResult& r = result.cooling;
    const CoolingOptions& o = a.cooling;
    const auto& last = r.points.back();
    std::cerr << fmt::format(
        "roughcool cool: eps={} mu={} beta0={} | model {} ({}), {} steps, {:.3g} ms\n"
        "  tau = {:.4g}: T = {:.6e}, R = {:.6e}, R/T = {:.6g}\n  wrote {} rows to {}\n",
        m.eps, m.mu, m.beta0, enum_name(r.model),
        r.model == CoolingModel::smooth ? "exact" : enum_name(o.method), r.stats.steps, result.seconds * 1e3,
        last.tau, last.T, last.R, last.R / last.T, r.points.size(), a.output.out_file);
  }
}

void add_cool_options(CLI::App& cmd, CoolArgs& a) {
  CLI::App* c = &cmd;
  CoolArgs* args = &a;
  args->material.add_to(*c);
  c->add_option("--T0", args->T0, "initial translational temperature T(0) (units of T_tr(0)), > 0")->capture_default_str();
  c->add_option("--R0", args->R0, fmt::format("initial rotational temperature R(0) = T_rot(0)/T_tr(0), in [0, {:g} T0]", max_initial_ratio))->capture_default_str();
  auto* tau = c->add_option("--tau", args->tau, "output times, comma separated, strictly increasing, >= 0 (instead of "
                                                "the log-spaced grid of --tau-min, --tau-max, --points)")
                  ->delimiter(',');
  // The explicit times and the grid are two ways of giving the same thing: both at once is refused.
  for (CLI::Option* grid_option : args->grid.add_to(*c)) tau->excludes(grid_option);
  add_enum_option(*c, "--method", args->cooling.method, "integrator");
  std::string floors;
  for (OdeMethod method : all_ode_methods)
    if (method != OdeMethod::rk4) floors += fmt::format("{}{} {:g}", floors.empty() ? "" : ", ", enum_name(method), min_rtol(method));
  c->add_option("--rtol", args->cooling.rtol,
                fmt::format("requested relative accuracy of T and R, in [floor, 0.5], the floor set by what each method "
                            "delivers: {}; not with rk4 (fixed step: --rk4-step)",
                            floors))
      ->capture_default_str()
      ->each([args](const std::string&) { args->rtol_given = true; });
  c->add_option("--atol", args->cooling.atol,
                "local absolute tolerance on ln T and ln(R/T), i.e. a per-step relative tolerance of T and R; "
                "0 = derived from --rtol (calibrated per method so that the global error stays below --rtol)")
      ->capture_default_str();
  c->add_option("--rk4-step", args->cooling.rk4_step, "rk4 only: fixed step in s = ln(sqrt(T0) tau)")
      ->capture_default_str();
  add_enum_option(*c, "--model", args->cooling.model,
                  "full (Eq. 18), small-mu (Eqs. 20-21), smooth (Haff, R constant), auto (cheapest model whose "
                  "a-priori error bound meets --rtol)");
  args->output.add_to(*c);
  args->plot.add_to(*c, "T, R and R/T against tau (log-log)");
}

const RegisterCommand reg = command<CoolArgs, CoolResult>(
    "cool",
    "Cooling curves T(tau), R(tau) of the homogeneous cooling state (Eq. 18): T = T_tr/T_tr(0), "
    "R = T_rot/T_tr(0), tau = nu sqrt(T_tr(0)) t. Defaults: the paper's Fig. 2 (eps = 0.9, mu = 0.5, beta0 = 0.5). "
    "Inputs for which T or R would leave [1e-307, 1e307] at an output time, which a double can hold, are refused "
    "naming the input to change (with R(0) = 0: mu below about 1e-150, or a first time below about 1e-300).",
    add_cool_options, run_cool, write_cool);

}  // namespace
}  // namespace roughcool::app
