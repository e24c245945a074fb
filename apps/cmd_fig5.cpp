// roughcool fig5: g(x) = x f(x), Eq. (23), for several mu (Fig. 5).
#include <fmt/format.h>

#include <cmath>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/phase_boundary.hpp"

namespace {

struct Fig5Cmd {
  double eps = 0.9, beta0 = 0.5, q = 0.4, x_min = 1.01, x_max = 6.0;
  int points = 200;
  std::vector<double> mu;
  roughcool::app::OutputOptions out;
};

static roughcool::app::RegisterCommand reg{"fig5", [](CLI::App& parent) {
  auto o = std::make_shared<Fig5Cmd>();
  auto* c = parent.add_subcommand(
      "fig5",
      "Fig. 5: g(x) = x f(x) of Eq. (23) against x = sqrt(1 + k/q) for several mu; zeros of g are stationary "
      "ratios k = R/T. Default mu: 0.5 mu1, mu1, (mu1 + mu2)/2, mu2, 2 mu2 (computed for eps, beta0).");
  c->add_option("--eps", o->eps, "normal restitution, in [0, 1)")->capture_default_str();
  c->add_option("--beta0", o->beta0, "tangential restitution of sticking contacts, in (-1, 1]")->capture_default_str();
  c->add_option("--q", o->q, "reduced moment of inertia, in (0, 2/3]")->capture_default_str();
  c->add_option("--mu", o->mu, "friction coefficients (list; 'inf' allowed)")->delimiter(',');
  c->add_option("--x-min", o->x_min, "smallest x, > 1")->capture_default_str();
  c->add_option("--x-max", o->x_max, "largest x, > x-min")->capture_default_str();
  c->add_option("--points", o->points, "number of x values (geometric in x - 1), >= 2")
      ->transform(roughcool::app::count_in_range("points", 2, 1e6))
      ->capture_default_str();
  o->out.add_to(*c, true);
  c->callback([o] {
    using namespace roughcool;
    app::require_range("eps", o->eps, 0.0, 1.0, "[0, 1]");
    if (!(o->x_min > 1.0) || !std::isfinite(o->x_min)) throw InvalidParameter("x-min", "(1, inf)", o->x_min);
    if (!(o->x_max > o->x_min) || !std::isfinite(o->x_max)) throw InvalidParameter("x-max", "> x-min", o->x_max);
    if (o->points < 2) throw InvalidParameter("points", ">= 2", static_cast<double>(o->points));
    std::vector<double> mus = o->mu;
    if (mus.empty()) {
      // At eps = 1 mu1 = mu2 = 0: the default family would be five copies of mu = 0.
      if (o->eps == 1.0) throw InvalidParameter("eps", "[0, 1) unless --mu is given", o->eps);
      const FoldPoint p = mu1_fold(o->eps, o->beta0, o->q);
      mus = {0.5 * p.mu1, p.mu1, 0.5 * (p.mu1 + p.mu2), p.mu2, 2.0 * p.mu2};
    }
    std::vector<AsymptoticFunction> fs;
    app::Table t{{"x"}, {}};
    for (double mu : mus) {
      Material m;
      m.eps = o->eps;
      m.beta0 = o->beta0;
      m.q = o->q;
      m.mu = mu;
      fs.emplace_back(m);
      t.columns.push_back(fmt::format("g(mu={})", mu));
    }
    const double l0 = std::log(o->x_min - 1.0), l1 = std::log(o->x_max - 1.0);
    for (int i = 0; i < o->points; ++i) {
      const double a = i + 1 == o->points ? o->x_max - 1.0 : std::exp(l0 + (l1 - l0) * i / (o->points - 1));  // x - 1
      const double x = 1.0 + a, alpha = a * (2.0 + a);
      std::vector<double> row{x};
      for (const auto& F : fs) row.push_back(x * F.f_alpha(alpha));
      t.rows.push_back(std::move(row));
    }
    auto meta = Provenance::for_command("fig5");
    nlohmann::ordered_json mj = nlohmann::ordered_json::array();
    for (double mu : mus) mj.push_back(json_number(mu));
    meta.set("eps", o->eps).set("beta0", o->beta0).set("q", o->q).set("mu", mj)
        .set("model", "g(x) = x f(x), Eq. (23)").set("method", "direct evaluation").set("seed", nullptr);
    app::write_table(meta, t, o->out.json, o->out.out_file);
  });
}};

}  // namespace
