// roughcool fig7: the crossover between the two phases in mu (paper Fig. 7): T(tau), R(tau) for a family of mu.
#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {
namespace {

struct Fig7Args {
  MaterialOptions material;
  OutputOptions output;
  std::vector<double> mus{0.01, 0.05, 0.1, 0.2, 0.5, 1.0, 10.0, infinity};
  double tau_max = 1e12, tau_min = 1e-2, rtol = 1e-10;
  int points = 57;
};

void run_fig7(const Fig7Args& a) {
  if (a.mus.empty()) throw InvalidParameter("mu-list", "one or more values in [0, inf]", "an empty list");
  require_range("tau-max", a.tau_max, 1e-300, 1e300, "(0, inf)");
  require_range("tau-min", a.tau_min, 1e-300, a.tau_max, "(0, tau-max)");
  if (!(a.tau_min < a.tau_max)) throw InvalidParameter("tau-min", "(0, tau-max)", a.tau_min);
  if (a.points < 2) throw InvalidParameter("points", "an integer >= 2", a.points);
  require_range("rtol", a.rtol, 1e-15, 0.5, "[1e-15, 0.5]");
  const auto taus = log_spaced(a.tau_min, a.tau_max, a.points);
  CoolingOptions o;
  o.rtol = a.rtol;
  Table t;
  t.columns = {"mu", "tau", "T", "R"};
  Material m = a.material.m;
  for (double mu : a.mus) {
    m.mu = mu;
    validate(m);
    const auto r = cool(m, 1.0, 0.0, taus, o);
    for (const auto& p : r.points) t.rows.push_back({mu, p.tau, p.T, p.R});
  }
  Provenance meta = Provenance::for_command("fig7");
  meta.material(a.material.m).set("mu", "see column mu").set("T0", 1.0).set("R0", 0.0).set("model", "full")
      .set("method", std::string(enum_name(o.method))).set("rtol", o.rtol);
  write_table(meta, t, a.output.json, a.output.out_file);
}

const RegisterCommand reg{"fig7", [](CLI::App& parent) {
  auto args = std::make_shared<Fig7Args>();
  args->material.m.eps = 0.97;
  args->material.m.beta0 = -0.99;
  auto* c = parent.add_subcommand(
      "fig7", "Crossover between the smooth and rough phases in mu (paper Fig. 7): T(tau) and R(tau) from Eq. (18) "
              "for a family of mu at fixed eps, beta0 (defaults eps = 0.97, beta0 = -0.99), T(0) = 1, R(0) = 0. "
              "Long CSV: mu,tau,T,R.");
  args->material.add_to(*c);
  c->remove_option(c->get_option("--mu"));  // the family is given by --mu-list; a single --mu would be ignored
  c->add_option("--mu-list", args->mus, "friction coefficients, comma separated ('inf' allowed)")->delimiter(',');
  c->add_option("--tau-max", args->tau_max, "last output time")->capture_default_str();
  c->add_option("--tau-min", args->tau_min, "first output time")->capture_default_str();
  c->add_option("--points", args->points, "log-spaced output times per curve")->capture_default_str();
  c->add_option("--rtol", args->rtol, "relative accuracy of T and R")->capture_default_str();
  args->output.add_to(*c);
  c->callback([args] { run_fig7(*args); });
}};

}  // namespace
}  // namespace roughcool::app
