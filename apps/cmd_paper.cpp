// roughcool paper: the paper's Figs. 1-10 computed again on one HTML page with report.md and a verdict table.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/compare/paper.hpp"
#include "roughcool/compare/report.hpp"

namespace roughcool::app {
namespace {

// Progress on stderr: stdout carries the result (the JSON with --json).
void print_progress(const std::string& s) { std::cerr << "roughcool paper: " << s << std::endl; }

struct PaperArgs : CommandArgs {
  compare::PaperConfig config;
  bool no_plots = false;
  bool json = false;
  compare::PaperProgress progress = print_progress;  ///< the observer of the run's progress
};

// --replicas: 0 or [2, 64], with the library's words for the range.
CLI::Validator paper_replicas_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0;
        if (CLI::detail::lexical_cast(text, x) && x == std::floor(x) && std::abs(x) <= compare::paper_max_replicas + 1 &&
            compare::paper_replicas_allowed(static_cast<int>(x))) {
          text = std::to_string(static_cast<int>(x));
          return {};
        }
        return fmt::format("replicas = {} is out of range: allowed {}", text, compare::paper_replicas_range());
      },
      compare::paper_replicas_range());
}

struct PaperResult {
  std::shared_ptr<compare::Paper> paper;
};

PaperResult run_paper(const PaperArgs& a) {
  compare::PaperConfig c = a.config;
  c.plots = !a.no_plots;
  auto paper = std::make_shared<compare::Paper>(c);
  // Processor time per replica as measured at the default density (docs/paper.md: 40 s quick with 2, 151 s full with 8).
  const double seconds = (c.quick ? 40.0 / 2 : 151.0 / 8) * paper->replicas();
  announce_long_work("paper",
                     fmt::format("{} mode, {} replicas: about {:.0f} s of processor time as measured in docs/paper.md, "
                                 "on one core",
                                 c.quick ? "quick" : "full", paper->replicas(), seconds),
                     seconds);
  paper->run(a.progress);
  return {paper};
}

void write_paper(const PaperResult& r, const PaperArgs& a) {
  const compare::Paper& p = *r.paper;
  if (a.json) {
    nlohmann::ordered_json figs = nlohmann::ordered_json::array();
    for (const auto& f : p.figures()) {
      auto j = compare::to_json(f);
      // The page carries the tables and notes; the JSON keeps the verdict and the measured numbers.
      j.erase("notes");
      j.erase("tables");
      figs.push_back(j);
    }
    print_json(p.provenance(), {{"figures", figs}, {"page", p.config().out_dir + "/index.html"},
                                {"report", p.config().out_dir + "/report.md"}, {"resumed_figures", p.resumed()}});
    return;
  }
  const double phi = compare::paper_packing_fraction(p.config().density);
  std::string out = fmt::format("roughcool paper ({}, {} replicas, phi = {}: {}): verdicts\n",
                                p.config().quick ? "quick" : "full", p.replicas(), phi,
                                compare::describe_packing_fraction(phi));
  for (const auto& f : p.figures())
    out += fmt::format("  Fig. {:2}: {:7} {}{}\n", f.figure, f.verdict,
                       std::isfinite(f.sigma) ? fmt::format("{:.1f} sigma", f.sigma)
                                              : fmt::format("|difference| {:.2g}", std::abs(f.value - f.reference)),
                       f.why.empty() ? std::string() : " - " + f.why);
  if (!p.sigma_reliable()) out += "caveat: " + p.sigma_note() + "\n";
  out += fmt::format("wrote {}/index.html and {}/report.md\n", p.config().out_dir, p.config().out_dir);
  write_stdout(out);
}

void add_paper_options(CLI::App& c, PaperArgs& a) {
  c.add_flag("--quick", a.config.quick, "the short version: 2 replicas, runs a decade shorter (about 40 s of CPU time)");
  c.add_option("-o,--out", a.config.out_dir, "output directory: index.html, report.md, images, runs/")->required();
  c.add_option("--replicas", a.config.replicas,
               "replicas of every simulation: " + compare::paper_replicas_range())
      ->transform(paper_replicas_value())
      ->capture_default_str();
  add_enum_option(c, "--paper-density", a.config.density,
                  "which reading of the paper's rho = 0.101 the simulations run at: diameter (a the diameter, as the "
                  "paper defines it: phi = 0.012625) or radius (phi = 0.101); the page and JSON record phi and its "
                  "reading");
  c.add_option("--seed", a.config.seed, "random seed of the simulations")->transform(seed_value())->capture_default_str();
  c.add_option("--threads", a.config.threads,
               fmt::format("threads for the replicas, an integer in [0, {}] (0 = all cores)", sim::max_threads))
      ->capture_default_str();
  c.add_flag("--force", a.config.force, "replace the files of another run in the output directory");
  c.add_flag("--json", a.json, "print the verdicts and provenance as one JSON object on stdout");
  c.add_flag("--no-plots", a.no_plots, "write the gnuplot scripts but do not run gnuplot");
}

const RegisterCommand reg = command<PaperArgs, PaperResult>(
    "paper",
    "The paper's Figs. 1-10 computed again: theory, event-driven simulation and DSMC, drawn by gnuplot on one "
    "page (DIR/index.html, DIR/report.md), with a computed verdict per figure (agrees / differs, by how many "
    "standard deviations, and the measured reason: closure, space or tail). An interrupted run resumes.",
    add_paper_options, run_paper, write_paper);

}  // namespace
}  // namespace roughcool::app
