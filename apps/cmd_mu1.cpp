// roughcool mu1: the fold mu1(eps, beta0) and mu2(eps), Eq. (27).
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/phase_boundary.hpp"

namespace {

struct Mu1Cmd {
  double eps = 0.9, beta0 = 0.5, q = 0.4;
  roughcool::app::OutputOptions out;
};

static roughcool::app::RegisterCommand reg{"mu1", [](CLI::App& parent) {
  auto o = std::make_shared<Mu1Cmd>();
  auto* c = parent.add_subcommand(
      "mu1",
      "Phase boundaries: mu1(eps, beta0), the friction at which f(x) of Eq. (23) first has a (double) zero - "
      "below it rotational energy survives for every initial state - and mu2(eps) = sqrt((1-eps)/(1+eps)), Eq. "
      "(27), above which f has exactly one zero. x_fold = sqrt(1 + k/q) at the double zero.");
  c->add_option("--eps", o->eps, "normal restitution coefficient, in [0, 1]")->capture_default_str();
  c->add_option("--beta0", o->beta0, "tangential restitution of sticking contacts, in (-1, 1]")->capture_default_str();
  c->add_option("--q", o->q, "reduced moment of inertia 4I/(m a^2), in (0, 2/3]")->capture_default_str();
  o->out.add_to(*c, false);
  c->callback([o] {
    using namespace roughcool;
    const FoldOptions fo;
    const FoldPoint p = mu1_fold(o->eps, o->beta0, o->q, fo);
    auto meta = Provenance::for_command("mu1");
    meta.set("eps", o->eps).set("beta0", o->beta0).set("q", o->q)
        .set("model", "fold of Eq. (23): f = 0 and df/dx = 0")
        .set("method", "global bracket on sign of max (1+y^2) f over all x > 1, then Newton on (log alpha, log mu)")
        .set("tolerance", fo.rel_tol)
        .set("seed", nullptr);
    nlohmann::ordered_json r;
    r["mu1"] = p.mu1;
    r["x_fold"] = json_number(p.x_fold);
    r["k_fold"] = json_number(p.q * p.alpha);
    r["mu2"] = p.mu2;
    r["newton_iterations"] = p.newton_iterations;
    r["residual_f"] = p.residual_f;
    r["residual_dfdx"] = p.residual_dfdx;
    if (o->out.json) {
      app::print_json(meta, r);
      return;
    }
    std::cout << fmt::format("mu1 = {}\nx_fold = {}\nmu2 = {}\n", p.mu1, p.x_fold, p.mu2);
  });
}};

}  // namespace
