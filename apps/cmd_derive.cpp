// roughcool derive: the derivation of the HCS equations, step by step, each step checked by two routes.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/compare/derivation.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {
namespace {

struct DeriveArgs : CommandArgs {
  MaterialOptions material;
  OutputOptions output;
  compare::DerivationOptions options;
};

struct DeriveResult {
  Material material;
  std::vector<compare::DerivationStep> steps;
  Provenance meta;
  int failed = 0;  ///< steps outside their tolerance
};

DeriveResult run_derive(const DeriveArgs& a) {
  const Material m = a.material.get();
  require_range("ratio", a.options.ratio, 0.0, 1e12, "[0, 1e12]");
  const auto steps = compare::derivation_walkthrough(m, a.options);
  Provenance meta = Provenance::for_command("derive");
  meta.material(m).set("ratio", a.options.ratio).set("samples", a.options.samples).set("seed", a.options.seed);
  int failed = 0;
  for (const auto& s : steps) failed += s.passed ? 0 : 1;
  return {m, steps, meta, failed};
}

void write_derive(const DeriveResult& r, const DeriveArgs& a) {
  const auto& [m, steps, meta, failed] = r;
  std::string text;
  if (a.output.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& s : steps)
      j.push_back({{"equations", s.equations}, {"claim", s.claim}, {"route_a", s.route_a}, {"route_b", s.route_b},
                   {"value_a", json_number(s.value_a)}, {"value_b", json_number(s.value_b)},
                   {"discrepancy", json_number(s.discrepancy)}, {"tolerance", s.tolerance}, {"why", s.why},
                   {"passed", s.passed}});
    text = json_text(meta, {{"steps", j}, {"failed", failed}});
  } else {
    text = fmt::format("# The HCS derivation, checked step by step (eps = {}, mu = {}, beta0 = {}, q = {})\n\n",
                       m.eps, m.mu, m.beta0, m.q);
    text += "| eq. | claim | route A | route B | A | B | discrepancy | tolerance | ok |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& s : steps)
      text += fmt::format("| {} | {} | {} | {} | {:.10g} | {:.10g} | {:.2e} | {:.1e} ({}) | {} |\n", s.equations,
                          s.claim, s.route_a, s.route_b, s.value_a, s.value_b, s.discrepancy, s.tolerance, s.why,
                          s.passed ? "yes" : "**NO**");
    text += fmt::format("\n{} of {} steps agree within their tolerance.\n", steps.size() - failed, steps.size());
    // What made it (the JSON form carries the same as "meta").
    text += "\n<!-- provenance\n";
    text += meta.lines();
    text += "-->\n";
  }
  write_output(a.output.out_file, text);
  if (failed > 0) throw SolverFailure(fmt::format("{} derivation step(s) outside their tolerance", failed));
}

void add_derive_options(CLI::App& c, DeriveArgs& a) {
  a.material.add_to(c);
  c.add_option("--ratio", a.options.ratio, "R/T of the state at which the rates are compared")->capture_default_str();
  c.add_option("--samples", a.options.samples, "Monte Carlo pairs")
      ->transform(count_in_range("samples", 1000, 1e10))
      ->capture_default_str();
  c.add_option("--seed", a.options.seed, "Monte Carlo seed")->check(seed_value("seed"))->capture_default_str();
  a.output.add_to(c);
}

const RegisterCommand reg = command<DeriveArgs, DeriveResult>(
    "derive",
    "Walk through the derivation of the HCS equations (collision rule -> Gaussian average -> Eq. 18 -> small-mu "
    "expansion -> asymptotic ratio -> mu2, mu1), checking every step numerically by two independent routes. "
    "Prints a Markdown table (or --json); exits 1 if any step fails.",
    add_derive_options, run_derive, write_derive);

}  // namespace
}  // namespace roughcool::app
