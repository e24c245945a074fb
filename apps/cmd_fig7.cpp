// roughcool fig7: the crossover between the two phases in mu (paper Fig. 7): T(tau), R(tau) for a family of mu.
#include "cli_common.hpp"
#include "command_registry.hpp"
#include <fmt/format.h>

#include "output.hpp"
#include "plot_output.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {
namespace {

struct Fig7Args : CommandArgs {
  MaterialOptions material{{0.97, 0.5, -0.99, -1.0, 0.4}};  ///< all but mu: the family is --mu-list
  OutputOptions output;
  std::vector<double> mus{0.01, 0.05, 0.1, 0.2, 0.5, 1.0, 10.0, infinity};
  TimeGridOptions grid{1e-2, 1e12, 57};
  double rtol = 1e-10;
  PlotOptions plot;
};

TableResult run_fig7(const Fig7Args& a) {
  if (a.mus.empty()) throw InvalidParameter("mu-list", "one or more values in [0, inf]", "an empty list");
  a.plot.check();
  // The grid and rtol are checked by the library (log_spaced, cool), once.
  const auto taus = a.grid.grid();
  CoolingOptions o;
  o.rtol = a.rtol;
  TableResult result{{{"mu", "tau", "T", "R"}, {}}, Provenance::for_command("fig7")};
  Material m = a.material.m;
  for (double mu : a.mus) {
    m.mu = mu;
    try {
      validate(m);
    } catch (const InvalidParameter& e) {
      if (e.name() != "mu") throw;
      throw InvalidParameter("mu-list", "values in [0, inf]", mu);  // a list item: its flag is --mu-list
    }
    const auto r = [&] {
      try {
        return cool(m, 1.0, 0.0, taus, o);
      } catch (const InvalidParameter& e) {
        if (e.name() == "tau") throw as_tau_max_refusal(e, a.grid.tau_max);
        throw;
      }
    }();
    for (const auto& p : r.points) result.table.rows.push_back({mu, p.tau, p.T, p.R});
  }
  result.meta.material(a.material.m).set("mu", "see column mu").set("T0", 1.0).set("R0", 0.0).set("model", "full")
      .set("method", std::string(enum_name(o.method))).set("rtol", o.rtol);
  return result;
}

void add_fig7_options(CLI::App& c, Fig7Args& a) {
  // The family is given by --mu-list; a single --mu would be ignored.
  a.material.add_to(c, material_all & ~material_mu);
  c.add_option("--mu-list", a.mus, "friction coefficients, comma separated ('inf' allowed)")->delimiter(',');
  a.grid.add_to(c);
  c.add_option("--rtol", a.rtol,
               fmt::format("relative accuracy of T and R (gsl-rk8pd), in [{:g}, 0.5]", min_rtol(OdeMethod::gsl_rk8pd)))
      ->capture_default_str();
  a.output.add_to(c);
  a.plot.add_to(c, "T and R against tau for each mu (log-log, Fig. 7)");
}

// Fig. 7: T and R against tau, one curve per mu (one data block per mu).
compare::Plot fig7_plot(const TableResult& r, const Fig7Args& a) {
  using namespace compare;
  const Material& m = a.material.m;
  Plot p;
  p.title = fmt::format("Fig. 7: crossover in mu; eps = {}, beta0 = {}, T(0) = 1, R(0) = 0", m.eps, m.beta0);
  p.provenance = r.meta;
  Panel T{"translational temperature", "tau", "T", AxisScale::automatic, AxisScale::automatic};
  Panel R{"rotational temperature", "tau", "R", AxisScale::automatic, AxisScale::automatic};
  T.key = R.key = "bottom left";
  for (const auto& row : r.table.rows) {
    // A new mu starts where the time starts again (a value may appear twice in the list).
    if (p.data.empty() || p.data.back().rows.back()[0] != row[0] || p.data.back().rows.back()[1] >= row[1]) {
      p.data.push_back({r.table.columns, {}});
      const int k = static_cast<int>(p.data.size());
      const std::string title = fmt::format("mu = {}", row[0]);
      T.curves.push_back({p.data.size() - 1, 2, 3, 0, CurveStyle::lines, title, k});
      R.curves.push_back({p.data.size() - 1, 2, 4, 0, CurveStyle::lines, title, k});
    }
    p.data.back().rows.push_back(row);
  }
  p.panels = {T, R};
  return p;
}

void write_fig7(const TableResult& r, const Fig7Args& a) { write_table_and_plot(r, a, fig7_plot); }

const RegisterCommand reg = command<Fig7Args, TableResult>(
    "fig7",
    "Crossover between the smooth and rough phases in mu (paper Fig. 7): T(tau) and R(tau) from Eq. (18) for a "
    "family of mu at fixed eps, beta0 (defaults eps = 0.97, beta0 = -0.99), T(0) = 1, R(0) = 0. Long CSV: mu,tau,T,R.",
    add_fig7_options, run_fig7, write_fig7);

}  // namespace
}  // namespace roughcool::app
