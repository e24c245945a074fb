// roughcool derive: the derivation of the HCS equations, step by step, each step checked by two routes.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/compare/derivation.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_montecarlo.hpp"

namespace roughcool::app {
namespace {

struct DeriveArgs : CommandArgs {
  MaterialOptions material;
  OutputOptions output;
  compare::DerivationOptions options;
  int step = 0;  ///< 0: all steps; K: step K alone, with its formulas
};

struct DeriveResult {
  Material material;
  std::vector<compare::DerivationStep> steps;
  Provenance meta;
  int failed = 0;  ///< steps whose routes disagree beyond the tolerance
};

DeriveResult run_derive(const DeriveArgs& a) {
  const Material m = a.material.get();
  const double pairs = static_cast<double>(a.options.samples);
  announce_long_work("derive", fmt::format("{:.3g} Monte Carlo pairs at about {:.0g} per second on one core", pairs,
                                           montecarlo_pairs_per_second),
                     pairs / montecarlo_pairs_per_second);
  const auto steps = a.step == 0 ? compare::derivation_walkthrough(m, a.options)
                                 : std::vector{compare::derivation_step(m, a.step, a.options)};
  Provenance meta = Provenance::for_command("derive");
  meta.material(m).set("ratio", a.options.ratio).set("samples", a.options.samples).set("seed", a.options.seed);
  if (a.step != 0) meta.set("step", a.step);
  int failed = 0;
  for (const auto& s : steps) failed += s.status == compare::StepStatus::disagrees ? 1 : 0;
  return {m, steps, meta, failed};
}

// One unit per column: relative errors in one, Monte Carlo standard errors in another, each with its tolerance.
std::string table_row(const compare::DerivationStep& s) {
  const bool na = s.status == compare::StepStatus::not_applicable;
  const bool sigma = s.unit == compare::Discrepancy::sigma;
  const auto value = [&](double v) { return na ? std::string("-") : fmt::format("{:.10g}", v); };
  const std::string d = na ? "-" : fmt::format("{:.1e}", s.discrepancy), t = na ? "-" : fmt::format("{:g}", s.tolerance);
  const char* status = na ? "n/a" : s.status == compare::StepStatus::agrees ? "yes" : "**NO**";
  return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", s.number, s.equations,
                     markdown_cell(s.claim), na ? "-" : markdown_cell(s.route_a), na ? "-" : markdown_cell(s.route_b), value(s.value_a),
                     value(s.value_b), sigma ? "-" : d, sigma ? "-" : t, sigma ? d : "-", sigma ? t : "-", status,
                     markdown_cell(s.why));
}

const char* const table_header =
    "| # | eq. | claim | route A | route B | A | B | rel. error | rel. tol. | MC σ | σ tol. | ok | why |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";

void write_derive(const DeriveResult& r, const DeriveArgs& a) {
  const auto& [m, steps, meta, failed] = r;
  std::string text;
  if (a.output.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& s : steps)
      j.push_back({{"step", s.number}, {"equations", s.equations}, {"claim", s.claim}, {"formulas", s.formulas},
                   {"route_a", s.route_a}, {"route_b", s.route_b}, {"value_a", json_number(s.value_a)},
                   {"value_b", json_number(s.value_b)},
                   {"unit", enum_name(s.unit)},
                   {"discrepancy", json_number(s.discrepancy)}, {"tolerance", s.tolerance},
                   {"status", enum_name(s.status)}, {"why", s.why}, {"passed", s.passed}});
    text = json_text(meta, {{"steps", j}, {"failed", failed}});
  } else {
    int applicable = 0;
    for (const auto& s : steps) applicable += s.status == compare::StepStatus::not_applicable ? 0 : 1;
    if (a.step != 0) {
      const auto& s = steps.front();
      text = fmt::format("## Step {}: {} - {}\n\n(eps = {}, mu = {}, beta0 = {}, q = {})\n\n", s.number, s.equations,
                         s.claim, m.eps, m.mu, m.beta0, m.q);
      std::string formulas = "    " + s.formulas;
      for (std::size_t i = 0; (i = formulas.find('\n', i)) != std::string::npos; i += 5) formulas.replace(i, 1, "\n    ");
      text += formulas + "\n\n";
    } else {
      text = fmt::format("# The HCS derivation, checked step by step (eps = {}, mu = {}, beta0 = {}, q = {})\n\n",
                         m.eps, m.mu, m.beta0, m.q);
    }
    text += table_header;
    for (const auto& s : steps) text += table_row(s);
    text += fmt::format("\n{} of {} applicable steps agree within their tolerance ({} not applicable here).\n",
                        applicable - failed, applicable, steps.size() - applicable);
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
  c.add_option("--ratio", a.options.ratio, "R/T of the state at which the rates are compared, [0, 1e12]")
      ->capture_default_str();
  c.add_option("--samples", a.options.samples,
               fmt::format("Monte Carlo pairs of each sampled step, at most {:g}", static_cast<double>(max_montecarlo_samples)))
      ->transform(count_in_range("samples", 1000, static_cast<double>(max_montecarlo_samples)))
      ->capture_default_str();
  c.add_option("--seed", a.options.seed, "Monte Carlo seed")->transform(seed_value())->capture_default_str();
  c.add_option("--step", a.step,
               fmt::format("print step K alone (1 ... {}), with its formulas; 0 = all steps",
                           compare::derivation_step_count()))
      ->transform(count_in_range("step", 0, compare::derivation_step_count()))
      ->capture_default_str();
  a.output.add_to(c);
  // derive prints a Markdown table, not CSV: say what --json replaces.
  c.get_option("--json")->description(
      "write the steps as one JSON object (parameters, method, version, steps with their formulas, routes, values and "
      "status) instead of the Markdown table with its provenance comment");
}

const RegisterCommand reg = command<DeriveArgs, DeriveResult>(
    "derive",
    "Walk through the derivation of the HCS equations (collision rule -> Gaussian average -> Eq. 18 -> small-mu "
    "expansion -> asymptotic ratio -> mu2, mu1), checking every step numerically by two independent routes. "
    "A step that cannot be posed at the given material says why (n/a). Prints a Markdown table (or --json); "
    "exits 1 if the two routes of any step disagree. docs/derivation.md explains every step.",
    add_derive_options, run_derive, write_derive);

}  // namespace
}  // namespace roughcool::app
