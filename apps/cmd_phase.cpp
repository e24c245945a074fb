// roughcool phase: the phase lines mu1(eps) and mu2(eps) at fixed beta0 (Fig. 4), or mu1(beta0) at fixed eps.
#include <fmt/format.h>

#include <cmath>
#include <string_view>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/phase_boundary.hpp"

namespace {

using Vary = roughcool::ContinuationParameter;

struct PhaseCmd {
  Vary vary = Vary::eps;
  double beta0 = 0.5, q = 0.4, eps_min = 0.0, eps_max = 1.0;
  double eps = 0.9, beta0_min = -0.99, beta0_max = 1.0;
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
  roughcool::app::add_enum_option(*c, "--vary", o->vary,
                                  "eps: line mu1(eps) at fixed --beta0 (Fig. 4); beta0: mu1(beta0) at fixed --eps");
  c->add_option("--beta0", o->beta0, "tangential restitution of sticking contacts, in (-1, 1] (--vary eps)")
      ->capture_default_str();
  c->add_option("--eps", o->eps, "normal restitution, in [0, 1] (--vary beta0)")->capture_default_str();
  c->add_option("--beta0-min", o->beta0_min, "smallest beta0, in (-1, 1] (--vary beta0)")->capture_default_str();
  c->add_option("--beta0-max", o->beta0_max, "largest beta0, in (-1, 1], > beta0-min (--vary beta0)")
      ->capture_default_str();
  c->add_option("--q", o->q, "reduced moment of inertia 4I/(m a^2), in (0, 2/3]")->capture_default_str();
  c->add_option("--points", o->points, "number of eps values, evenly spaced, >= 2")
      ->transform(roughcool::app::count_in_range("points", 2, 1e6))
      ->capture_default_str();
  c->add_option("--eps-min", o->eps_min, "smallest eps, in [0, 1]")->capture_default_str();
  c->add_option("--eps-max", o->eps_max, "largest eps, in [0, 1], > eps-min")->capture_default_str();
  o->out.add_to(*c, true);
  c->callback([o, c] {
    using namespace roughcool;
    // Each mode has its own options; one of the other mode would be ignored.
    const bool vary_eps = o->vary == Vary::eps;
    for (const char* flag : {"--eps", "--beta0-min", "--beta0-max", "--beta0", "--eps-min", "--eps-max"}) {
      const std::string_view f = flag;
      const bool for_eps_line = f == "--beta0" || f == "--eps-min" || f == "--eps-max";
      if (c->count(flag) > 0 && for_eps_line != vary_eps)
        throw InputError(fmt::format("{} is used with --vary {} only, not with --vary {}", flag,
                                     for_eps_line ? "eps" : "beta0", vary_eps ? "eps" : "beta0"));
    }
    if (o->points < 2) throw InvalidParameter("points", ">= 2", static_cast<double>(o->points));
    auto grid = [&](double lo, double hi) {
      std::vector<double> g(o->points);
      for (int i = 0; i < o->points; ++i) g[i] = i + 1 == o->points ? hi : lo + (hi - lo) * i / (o->points - 1);
      return g;
    };
    auto meta = Provenance::for_command("phase");
    std::vector<FoldPoint> line;
    app::Table t;
    if (o->vary == Vary::eps) {
      app::require_range("eps-min", o->eps_min, 0.0, 1.0, "[0, 1]");
      app::require_range("eps-max", o->eps_max, 0.0, 1.0, "[0, 1]");
      if (!(o->eps_max > o->eps_min)) throw InvalidParameter("eps-max", "> eps-min", o->eps_max);
      line = phase_line(o->beta0, grid(o->eps_min, o->eps_max), o->q);
      meta.set("vary", "eps").set("beta0", o->beta0).set("eps_min", o->eps_min).set("eps_max", o->eps_max);
      t.columns = {"eps", "mu1", "mu2"};
      for (const auto& p : line) t.rows.push_back({p.eps, p.mu1, p.mu2});
    } else {
      if (!(o->beta0_min > -1.0 && o->beta0_min <= 1.0)) throw InvalidParameter("beta0-min", "(-1, 1]", o->beta0_min);
      if (!(o->beta0_max > -1.0 && o->beta0_max <= 1.0)) throw InvalidParameter("beta0-max", "(-1, 1]", o->beta0_max);
      if (!(o->beta0_max > o->beta0_min)) throw InvalidParameter("beta0-max", "> beta0-min", o->beta0_max);
      line = phase_line_beta0(o->eps, grid(o->beta0_min, o->beta0_max), o->q);
      meta.set("vary", "beta0").set("eps", o->eps).set("beta0_min", o->beta0_min).set("beta0_max", o->beta0_max);
      t.columns = {"beta0", "mu1", "mu2"};
      for (const auto& p : line) t.rows.push_back({p.beta0, p.mu1, p.mu2});
    }
    meta.set("q", o->q).set("points", o->points)
        .set("model", "mu1: fold of Eq. (23) (f = df/dx = 0); mu2: Eq. (27)")
        .set("method", "pseudo-arclength continuation in (log alpha, log mu, parameter) + Newton at each point")
        .set("tolerance", FoldOptions{}.rel_tol)
        .set("seed", nullptr)
        .set("note", "at eps = 1 mu1 = mu2 = 0 (the fold has moved to x = inf)");
    app::write_table(meta, t, o->out.json, o->out.out_file);
  });
}};

}  // namespace
