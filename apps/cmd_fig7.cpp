// roughcool fig7: the crossover between the two phases in mu (paper Fig. 7): T(tau), R(tau) for a family of mu.
#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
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
};

TableResult run_fig7(const Fig7Args& a) {
  if (a.mus.empty()) throw InvalidParameter("mu-list", "one or more values in [0, inf]", "an empty list");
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
    const auto r = cool(m, 1.0, 0.0, taus, o);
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
  c.add_option("--rtol", a.rtol, "relative accuracy of T and R")->capture_default_str();
  a.output.add_to(c);
}

const RegisterCommand reg = command<Fig7Args, TableResult>(
    "fig7",
    "Crossover between the smooth and rough phases in mu (paper Fig. 7): T(tau) and R(tau) from Eq. (18) for a "
    "family of mu at fixed eps, beta0 (defaults eps = 0.97, beta0 = -0.99), T(0) = 1, R(0) = 0. Long CSV: mu,tau,T,R.",
    add_fig7_options, run_fig7, write_table_result<Fig7Args>);

}  // namespace
}  // namespace roughcool::app
