// roughcool phase: the phase lines mu1(eps) and mu2(eps) at fixed beta0 (Fig. 4), or mu1(beta0) at fixed eps.
#include <cmath>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/phase_boundary.hpp"

namespace {

struct PhaseCmd {
  double beta0 = 0.5, q = 0.4, eps_min = 0.0, eps_max = 1.0;
  int points = 101;
  roughcool::app::OutputOptions out;
};

static roughcool::app::RegisterCommand reg{"phase", [](CLI::App& parent) {
  auto o = std::make_shared<PhaseCmd>();
  auto* c = parent.add_subcommand(
      "phase",
      "Phase diagram at fixed beta0 (Fig. 4): columns eps, mu1, mu2. mu < mu1: smooth phase (rotational energy "
      "survives), mu1 < mu < mu2: intermediate (depends on R(0)/T(0)), mu > mu2: rough (constant R/T). mu1 by "
      "pseudo-arclength continuation of the fold of Eq. (23), corrected by Newton at each eps.");
  c->add_option("--beta0", o->beta0, "tangential restitution of sticking contacts, in (-1, 1]")->capture_default_str();
  c->add_option("--q", o->q, "reduced moment of inertia 4I/(m a^2), in (0, 2/3]")->capture_default_str();
  c->add_option("--points", o->points, "number of eps values, evenly spaced, >= 2")->capture_default_str();
  c->add_option("--eps-min", o->eps_min, "smallest eps, in [0, 1]")->capture_default_str();
  c->add_option("--eps-max", o->eps_max, "largest eps, in [0, 1], > eps-min")->capture_default_str();
  o->out.add_to(*c, true);
  c->callback([o] {
    using namespace roughcool;
    app::require_range("eps-min", o->eps_min, 0.0, 1.0, "[0, 1]");
    app::require_range("eps-max", o->eps_max, 0.0, 1.0, "[0, 1]");
    if (!(o->eps_max > o->eps_min)) throw InvalidParameter("eps-max", "> eps-min", o->eps_max);
    if (o->points < 2) throw InvalidParameter("points", ">= 2", static_cast<double>(o->points));
    std::vector<double> eps(o->points);
    for (int i = 0; i < o->points; ++i)
      eps[i] = i + 1 == o->points ? o->eps_max : o->eps_min + (o->eps_max - o->eps_min) * i / (o->points - 1);
    const auto line = phase_line(o->beta0, eps, o->q);
    auto meta = app::Metadata::for_command("phase");
    meta.set("beta0", o->beta0).set("q", o->q).set("eps_min", o->eps_min).set("eps_max", o->eps_max)
        .set("points", o->points)
        .set("model", "mu1: fold of Eq. (23) (f = df/dx = 0); mu2: Eq. (27)")
        .set("method", "pseudo-arclength continuation in (log alpha, log mu, eps) + Newton at each eps")
        .set("tolerance", FoldOptions{}.rel_tol)
        .set("seed", nullptr)
        .set("note", "at eps = 1 mu1 = mu2 = 0 (the fold has moved to x = inf)");
    app::Table t{{"eps", "mu1", "mu2"}, {}};
    for (const auto& p : line) t.rows.push_back({p.eps, p.mu1, p.mu2});
    app::write_table(meta, t, o->out.effective() == app::Format::json, o->out.out_file);
  });
}};

}  // namespace
