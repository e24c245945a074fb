// roughcool fig6: asymptotic ratio R/T against eps for a family of mu, from R(0) = 0 (Fig. 6).
#include <fmt/format.h>

#include <cmath>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/error.hpp"

namespace {

struct Fig6Cmd {
  double beta0 = 0.5, q = 0.4;
  int points = 101;
  std::vector<double> mu{0.01, 0.05, 0.1, 0.2, 0.5, 1.0, roughcool::infinity};
  roughcool::app::OutputOptions out;
};

static roughcool::app::RegisterCommand reg{"fig6", [](CLI::App& parent) {
  auto o = std::make_shared<Fig6Cmd>();
  auto* c = parent.add_subcommand(
      "fig6",
      "Fig. 6: asymptotic ratio R/T against eps (evenly spaced in [0, 1]) for several mu, starting from "
      "R(0) = 0: the smallest (stable) zero of Eq. (23). Where f has no zero R/T grows without bound "
      "(rotational energy survives) and the value is written as inf - never NaN.");
  c->add_option("--beta0", o->beta0, "tangential restitution of sticking contacts, in (-1, 1]")->capture_default_str();
  c->add_option("--q", o->q, "reduced moment of inertia, in (0, 2/3]")->capture_default_str();
  c->add_option("--mu", o->mu, "friction coefficients (list; 'inf' allowed)")->delimiter(',');
  c->add_option("--points", o->points, "number of eps values, >= 2")
      ->transform(roughcool::app::count_in_range("points", 2, 1e6))
      ->capture_default_str();
  o->out.add_to(*c, true);
  c->callback([o] {
    using namespace roughcool;
    if (o->points < 2) throw InvalidParameter("points", ">= 2", static_cast<double>(o->points));
    app::Table t{{"eps"}, {}};
    for (double mu : o->mu) t.columns.push_back(fmt::format("k(mu={})", mu));
    for (int i = 0; i < o->points; ++i) {
      const double eps = static_cast<double>(i) / (o->points - 1);
      std::vector<double> row{eps};
      for (double mu : o->mu) {
        Material m;
        m.eps = eps;
        m.beta0 = o->beta0;
        m.q = o->q;
        m.mu = mu;
        // mu = 0: no tangential impulse, so from R(0) = 0 no spin is ever made and R/T stays 0 (f has no zero
        // there, but "grows without bound" would describe a start with R(0) > 0, not this one).
        const AsymptoticState st = asymptotic_state(m);
        row.push_back(mu == 0.0 ? 0.0 : st.zeros.empty() ? infinity : st.zeros.front().k);
      }
      t.rows.push_back(std::move(row));
    }
    auto meta = Provenance::for_command("fig6");
    nlohmann::ordered_json mj = nlohmann::ordered_json::array();
    for (double mu : o->mu) mj.push_back(json_number(mu));
    meta.set("beta0", o->beta0).set("q", o->q).set("mu", mj).set("R0", 0.0)
        .set("model", "smallest zero of Eq. (23): the stable ratio reached from R(0) = 0")
        .set("method", "asymptotic_state (docs/phase.md)")
        .set("missing_value", "inf = no zero: R/T grows without bound, rotational energy survives; mu = 0 gives 0 "
                              "(no spin is made from R(0) = 0)")
        .set("seed", nullptr);
    app::write_table(meta, t, o->out.json, o->out.out_file);
  });
}};

}  // namespace
