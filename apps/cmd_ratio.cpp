// roughcool ratio: the stationary ratios k = T_rot/T_tr of Eq. (23), their stability and the phase.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/asymptotic.hpp"

namespace {

struct RatioCmd {
  roughcool::app::MaterialOptions mat;
  roughcool::app::OutputOptions out;
};

static roughcool::app::RegisterCommand reg{"ratio", [](CLI::App& parent) {
  auto opts = std::make_shared<RatioCmd>();
  auto* c = parent.add_subcommand(
      "ratio",
      "Asymptotic ratio k = T_rot/T_tr of the homogeneous cooling state: every zero x0 of f(x), Eq. (23), as "
      "k = q (x0^2 - 1), ascending, with its stability under the flow dk/dtau = -(k/2) sqrt(T) f. Phase: rough "
      "(one stable k), intermediate (stable k and unstable k; R(0)/T(0) above the unstable one = critical_ratio "
      "lets rotational energy survive), smooth (no zero: R/T grows without bound, rotational energy survives).");
  opts->mat.add_to(*c);
  opts->out.add_to(*c, false);
  c->callback([opts] {
    using namespace roughcool;
    const Material m = opts->mat.get();
    const AsymptoticState st = asymptotic_state(m);
    auto meta = Provenance::for_command("ratio").material(m);
    meta.set("model", "HCS Eqs. (18), (23)-(27) of Herbst, Huthmann & Zippelius (2000)")
        .set("method", std::string("zero count from the unique maximum of (1+y^2) f (docs/phase.md); ") + st.method)
        .set("tolerance", "TOMS 748 on alpha = x^2 - 1 to 52 bits")
        .set("seed", nullptr);
    nlohmann::ordered_json r;
    r["k"] = nlohmann::ordered_json::array();
    r["x"] = nlohmann::ordered_json::array();
    r["stability"] = nlohmann::ordered_json::array();
    for (const auto& z : st.zeros) {
      r["k"].push_back(z.k);
      r["x"].push_back(z.x);
      r["stability"].push_back(std::string(enum_name(z.stability)));
    }
    r["phase"] = std::string(enum_name(st.phase));
    r["critical_ratio"] = st.critical_ratio ? nlohmann::ordered_json(*st.critical_ratio) : nlohmann::ordered_json();
    r["limit_large_x"] = json_number(AsymptoticFunction(m).limit_large_x());
    if (opts->out.json) {
      app::print_json(meta, r);
      return;
    }
    std::cout << meta.lines("# ");
    std::cout << "phase: " << enum_name(st.phase) << "\n";
    for (const auto& z : st.zeros) std::cout << fmt::format("k = {}  (x0 = {}, {})\n", z.k, z.x, enum_name(z.stability));
    if (st.critical_ratio) std::cout << fmt::format("critical_ratio = {}\n", *st.critical_ratio);
  });
}};

}  // namespace
