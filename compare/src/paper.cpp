// The paper's figures in one run: the driver (directory, resumption, provenance), the statistics and verdicts of
// the simulated figures, and the page (index.html) and report.md. The figures themselves: paper_figures.cpp.
#include "roughcool/compare/paper.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "roughcool/compare/paper_figures.hpp"
#include "roughcool/compare/plot.hpp"
#include "roughcool/compare/report.hpp"
#include "roughcool/sim/dsmc.hpp"
#include "roughcool/sim/protocol.hpp"
#include "roughcool/sim/simulation.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/output_file.hpp"
#include "roughcool/version.hpp"

namespace roughcool::compare {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }
double number_of(const Json& j) { return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN(); }

// The file that says which run a directory holds: its parameters. A directory with it and the same parameters
// is resumed; with other parameters it is refused unless forced.
constexpr const char* run_file = "paper-run.json";

bool is_paper_file(const std::string& name) {
  if (name == run_file || name == "index.html" || name == "report.md" || name == "paper.json" ||
      name == "gnuplot.log" || name == "runs")
    return true;
  // figNN.json, figNN*.png, figNN*.gp
  return name.size() > 5 && name.compare(0, 3, "fig") == 0 &&
         (name.ends_with(".json") || name.ends_with(".png") || name.ends_with(".gp"));
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

// "4.10 σ (differs beyond 19.2 σ, 2 degrees of freedom)"
std::string sigmas_with_critical(double sigma, double dof, double critical) {
  if (!std::isfinite(sigma)) return "-";
  if (!std::isfinite(dof)) return fmt::format("{:.2f} σ", sigma);
  return fmt::format("{:.2f} σ (differs beyond {:.3g} σ: Student's t, {:.3g} dof)", sigma, critical, dof);
}

std::string sigma_text(const FigureResult& f) {
  if (std::isfinite(f.sigma)) return sigmas_with_critical(f.sigma, f.dof, f.critical);
  if (std::isfinite(f.value) && std::isfinite(f.reference))
    return fmt::format("|Δ| = {:.2g} (tolerance {:.2g})", std::abs(f.value - f.reference), f.tolerance);
  return "-";
}

std::string md_vs_dsmc_text(const FigureResult& f) {
  if (f.md_vs_dsmc.empty()) return "-";
  return fmt::format("{}, {} ({})", f.md_vs_dsmc, sigmas_with_critical(f.md_vs_dsmc_sigma, f.md_vs_dsmc_dof,
                                                                     f.md_vs_dsmc_critical),
                     f.md_vs_dsmc_quantity);
}

std::string paper_text(const FigureResult& f) {
  if (!f.as_in_paper) return f.paper_says + " [undetermined here]";
  return f.paper_says + (*f.as_in_paper ? " [as found here]" : " [not as found here]");
}

}  // namespace

double paper_differs_probability() { return std::erfc(paper_agree_sigma / std::sqrt(2.0)); }

double paper_differs_critical(double dof) {
  if (!(dof > 0)) return std::numeric_limits<double>::infinity();
  if (std::isinf(dof)) return paper_agree_sigma;
  return boost::math::quantile(boost::math::students_t(dof), 1.0 - 0.5 * paper_differs_probability());
}

const char* paper_verdict(double sigmas, double dof) {
  if (!(sigmas >= 0)) return verdict_undetermined;
  if (sigmas <= paper_agree_sigma) return verdict_agrees;
  return sigmas > paper_differs_critical(dof) ? verdict_differs : verdict_undetermined;
}

Json to_json(const FigureResult& f) {
  return Json{{"figure", f.figure},
              {"title", f.title},
              {"verdict", f.verdict},
              {"compared", f.compared},
              {"quantity", f.quantity},
              {"statistic", f.statistic},
              {"value", number(f.value)},
              {"reference", number(f.reference)},
              {"sigma", number(f.sigma)},
              {"tolerance", number(f.tolerance)},
              {"dof", number(f.dof)},
              {"critical", number(f.critical)},
              {"md_vs_dsmc", f.md_vs_dsmc.empty() ? Json(nullptr) : Json(f.md_vs_dsmc)},
              {"md_vs_dsmc_sigma", number(f.md_vs_dsmc_sigma)},
              {"md_vs_dsmc_dof", number(f.md_vs_dsmc_dof)},
              {"md_vs_dsmc_critical", number(f.md_vs_dsmc_critical)},
              {"md_vs_dsmc_quantity", f.md_vs_dsmc_quantity},
              {"reasons", f.reasons},
              {"why", f.why},
              {"paper_says", f.paper_says},
              {"as_in_paper", f.as_in_paper ? Json(*f.as_in_paper) : Json(nullptr)},
              {"images", f.images},
              {"notes", f.notes},
              {"tables", f.tables},
              {"details", f.details}};
}

FigureResult figure_from_json(const Json& j) {
  FigureResult f;
  try {
    f.figure = j.at("figure").get<int>();
    f.title = j.at("title").get<std::string>();
    f.verdict = j.at("verdict").get<std::string>();
    f.compared = j.at("compared").get<std::string>();
    f.quantity = j.at("quantity").get<std::string>();
    f.statistic = j.at("statistic").get<std::string>();
    f.value = number_of(j.at("value"));
    f.reference = number_of(j.at("reference"));
    f.sigma = number_of(j.at("sigma"));
    f.tolerance = number_of(j.at("tolerance"));
    f.dof = number_of(j.at("dof"));
    f.critical = number_of(j.at("critical"));
    f.md_vs_dsmc = j.at("md_vs_dsmc").is_null() ? std::string() : j.at("md_vs_dsmc").get<std::string>();
    f.md_vs_dsmc_sigma = number_of(j.at("md_vs_dsmc_sigma"));
    f.md_vs_dsmc_dof = number_of(j.at("md_vs_dsmc_dof"));
    f.md_vs_dsmc_critical = number_of(j.at("md_vs_dsmc_critical"));
    f.md_vs_dsmc_quantity = j.at("md_vs_dsmc_quantity").get<std::string>();
    f.reasons = j.at("reasons").get<std::vector<std::string>>();
    f.why = j.at("why").get<std::string>();
    f.paper_says = j.at("paper_says").get<std::string>();
    f.as_in_paper = j.at("as_in_paper").is_null() ? std::optional<bool>() : j.at("as_in_paper").get<bool>();
    f.images = j.at("images").get<std::vector<std::string>>();
    f.notes = j.at("notes").get<std::vector<std::string>>();
    f.tables = j.at("tables");
    f.details = j.at("details");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("not a figure of roughcool paper: {}", e.what()));
  }
  const auto known = [](const std::string& v) {
    return v == verdict_agrees || v == verdict_differs || v == verdict_undetermined;
  };
  if (!known(f.verdict)) throw InputError(fmt::format("figure {}: unknown verdict '{}'", f.figure, f.verdict));
  if (!f.md_vs_dsmc.empty() && !known(f.md_vs_dsmc))
    throw InputError(fmt::format("figure {}: unknown MD vs DSMC verdict '{}'", f.figure, f.md_vs_dsmc));
  return f;
}

bool paper_replicas_allowed(int replicas) {
  return replicas == 0 || (replicas >= 2 && replicas <= paper_max_replicas);
}

std::string paper_replicas_range() {
  return fmt::format("0 (the mode's default: 2 quick, 8 full) or an integer in [2, {}]", paper_max_replicas);
}

Paper::Paper(PaperConfig config) : c_(std::move(config)) {
  if (!paper_replicas_allowed(c_.replicas)) throw InvalidParameter("replicas", paper_replicas_range(), c_.replicas);
  sim::validate_replicas(replicas(), c_.threads);
  if (c_.out_dir.empty()) throw InvalidParameter("out", "a directory name", "''");
  // Every scene's parameters are checked before anything is written.
  for (const auto& s : detail::paper_scenes(c_.quick, replicas(), c_.seed, c_.density)) detail::validate(s);
  const fs::path dir(c_.out_dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(fmt::format("output directory '{}' is a file, not a directory", c_.out_dir));
  if (fs::is_directory(dir, ec)) {
    const fs::path marker = dir / run_file;
    const std::string mine = provenance().fields().dump();
    bool foreign = false;
    std::string what;
    if (fs::exists(marker)) {
      std::ifstream in(marker);
      std::stringstream ss;
      ss << in.rdbuf();
      Json other;
      try {
        other = Json::parse(ss.str());
      } catch (const nlohmann::json::exception&) {
        other = Json();
      }
      if (other.dump() != mine) {
        foreign = true;
        what = "the files of a run with other parameters";
        // Name the first parameter that differs, with both values.
        const Json me = provenance().fields();
        if (other.is_object()) {
          for (auto it = me.begin(); it != me.end(); ++it) {
            const auto o = other.find(it.key());
            const std::string theirs = o == other.end() ? std::string("none") : o->dump();
            if (o == other.end() || *o != it.value()) {
              what += fmt::format(" ({} = {} there, {} here)", it.key(), theirs, it.value().dump());
              break;
            }
          }
        }
      }
    } else {
      for (const auto& e : fs::directory_iterator(dir, ec)) {
        (void)e;
        foreign = true;
        what = "files of no paper run";
        break;
      }
    }
    if (foreign && !c_.force)
      throw sim::DirectoryInUse(fmt::format("output directory '{}' holds {}: replace them or choose another directory",
                                            c_.out_dir, what),
                                false);
    if (foreign) {
      // Forced: the files of a paper run are replaced, never a file of the user's.
      for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (!is_paper_file(name)) continue;
        fs::remove_all(e.path(), ec);
        if (ec) throw InputError(fmt::format("cannot remove '{}': {}", e.path().string(), ec.message()));
      }
    }
  }
}

int Paper::replicas() const { return c_.replicas > 0 ? c_.replicas : (c_.quick ? 2 : 8); }

std::string Paper::sigma_note() const {
  const std::string from = fmt::format("The standard deviations (σ) of Figs. 2, 3, 8, 9 and 10 are from the spread "
                                       "over {} event-driven replicas ({} of DSMC)",
                                       replicas(), detail::paper_dsmc_replicas(c_.quick, replicas()));
  const std::string rule = fmt::format(
      "a deviation beyond 3 σ differs only beyond Student's t critical value for {} replicas, {:.3g} σ, and is "
      "undetermined between",
      replicas(), paper_differs_critical(replicas() - 1));
  if (sigma_reliable()) return fmt::format("{}; {}.", from, rule);
  return fmt::format("{}: with fewer than {} replicas they are rough (a spread from {} values can be off by a factor of "
                     "several either way), so read them as indications, not measurements; the verdicts allow for it ({}); "
                     "a run with {} or more replicas (the full mode) gives the σ to quote.",
                     from, paper_reliable_replicas, replicas(), rule, paper_reliable_replicas);
}

Provenance Paper::provenance() const {
  Provenance p = Provenance::for_command("paper");
  const double phi = paper_packing_fraction(c_.density);
  p.set("paper", "Herbst, Huthmann & Zippelius, Granular Matter 2 (2000) 211, Figs. 1-10")
      .set("mode", c_.quick ? "quick" : "full")
      .set("replicas", replicas())
      .set("seed", c_.seed)
      .set("seeds", fmt::format("every simulation: seed {}, replica k has stream k (0..{})", c_.seed, replicas() - 1))
      .set("N", detail::paper_md_N)
      .set("phi", phi)
      .set("phi_reading", describe_packing_fraction(phi))
      .set("paper_density", std::string(enum_name(c_.density)))
      .set("dsmc_phi", sim::dsmc_packing_fraction_note)
      .set("sigma_replicas", replicas())
      .set("sigma_reliable", sigma_reliable())
      .set("sigma_note", sigma_note())
      .set("dsmc_N", detail::paper_dsmc_N(c_.quick))
      .set("dsmc_replicas", detail::paper_dsmc_replicas(c_.quick, replicas()))
      .set("theory", "Eq. (18) closed form, gsl-rk8pd, rtol 1e-10; Eq. (23) zeros; mu1 fold by Newton, rel. tol 1e-13")
      .set("simulation", "event-driven molecular dynamics, the paper's protocol (lattice start, 200 collisions per "
                         "particle elastic and smooth, then the switch), linked cells")
      .set("dsmc", "DSMC of the homogeneous Boltzmann-Enskog equation (no positions)")
      .set("verdict_rule", fmt::format("agrees when |deviation| <= {} sigma (per-replica spread: standard error of the "
                                       "mean, or of the median where fast spinners hold more than {} of E_rot); differs "
                                       "beyond the Student-t critical value at the two-sided level {:.4g} with the "
                                       "degrees of freedom of the spread (replicas - 1; Welch-Satterthwaite for MD "
                                       "against DSMC); undetermined between; theory figures: printed values to {}, "
                                       "rounding-level checks to their stated tolerance",
                                       paper_agree_sigma, paper_median_share, paper_differs_probability(),
                                       paper_printed_tolerance))
      .set("reasons", fmt::format("closure: DSMC differs from the theory too (by the same rule, same sign); space: the "
                                  "event-driven run differs from DSMC and is not homogeneous (roughcool analyze); "
                                  "tail: fast spinners (|omega| > 10 median) hold more than {} of E_rot",
                                  paper_tail_share))
      .set("tc_rule", detail::tc_rule_text())
      .set("plots", c_.plots);
  return p;
}

Json Paper::json() const {
  Json figs = Json::array();
  for (const auto& f : figures_) figs.push_back(to_json(f));
  return Json{{"figures", figs}, {"meta", provenance().fields()}};
}

namespace {

// The diagnostics of the final event-driven snapshots of Figs. 2, 3 and 8 (roughcool analyze), median and spread
// over the replicas: what any reason of a difference between MD and the theory is read from.
const std::vector<std::string> diagnostics_header{
    "figure", "phi (reading)", "replicas", "flow_energy_fraction: median (spread)", "homogeneous",
    "fast_spinner_share: median (spread)", "log-normal KS verdict: consistent in"};
const char* diagnostics_caption =
    "The analysis of the final event-driven snapshots (roughcool analyze, grid 4) behind the reasons above: the flow "
    "energy fraction and the share of E_rot held by fast spinners (|omega| above 10 times the median) as the median "
    "over the replicas with the spread of the median; how many replicas are homogeneous (every spatial quantity "
    "below its bound, docs/analyze.md); in how many the KS test does not reject a log-normal ln|omega| at 5 %.";

std::vector<std::vector<std::string>> diagnostics_rows(const std::vector<FigureResult>& figs) {
  std::vector<std::vector<std::string>> rows;
  const auto g = [](const Json& j, const char* k) {
    return j.contains(k) && j[k].is_number() ? fmt::format("{:.3g}", j[k].get<double>()) : std::string("-");
  };
  const auto count = [](const Json& j, const char* k) {
    return j.contains(k) && j[k].is_number() ? std::to_string(j[k].get<long long>()) : std::string("-");
  };
  for (const auto& f : figs) {
    if (f.figure != 2 && f.figure != 3 && f.figure != 8) continue;
    if (!f.details.contains("spatial") || !f.details["spatial"].is_object()) continue;
    const Json& d = f.details["spatial"];
    std::string phi = "-";
    if (f.details.contains("scene") && f.details["scene"].contains("phi"))
      phi = fmt::format("{} ({})", f.details["scene"]["phi"].dump(),
                        f.details["scene"].value("phi_reading", std::string("-")));
    rows.push_back({std::to_string(f.figure), phi, count(d, "replicas"),
                    fmt::format("{} ({})", g(d, "flow_energy_fraction_median"), g(d, "flow_energy_fraction_spread")),
                    fmt::format("{} of {}", count(d, "homogeneous_replicas"), count(d, "replicas")),
                    fmt::format("{} ({})", g(d, "fast_spinner_share_median"), g(d, "fast_spinner_share_spread")),
                    fmt::format("{} of {}", count(d, "lognormal_consistent_replicas"), count(d, "spin_replicas"))});
  }
  return rows;
}

// A table {"caption", "header", "rows"} in Markdown and in HTML.
std::string md_table(const Json& t) {
  std::string md = t.at("caption").get<std::string>() + "\n\n|";
  for (const auto& h : t.at("header")) md += fmt::format(" {} |", md_cell(h.get<std::string>()));
  md += "\n|";
  for (std::size_t i = 0; i < t.at("header").size(); ++i) md += "---|";
  md += "\n";
  for (const auto& r : t.at("rows")) {
    md += "|";
    for (const auto& c : r) md += fmt::format(" {} |", md_cell(c.get<std::string>()));
    md += "\n";
  }
  return md + "\n";
}

std::string html_table(const Json& t) {
  std::string h = fmt::format("<p>{}</p>\n<table><tr>", html_escape(t.at("caption").get<std::string>()));
  for (const auto& c : t.at("header")) h += fmt::format("<th>{}</th>", html_escape(c.get<std::string>()));
  h += "</tr>\n";
  for (const auto& r : t.at("rows")) {
    h += "<tr>";
    for (const auto& c : r) h += fmt::format("<td>{}</td>", html_escape(c.get<std::string>()));
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

void write_page(const fs::path& dir, const std::vector<FigureResult>& figs, const Provenance& meta, double seconds,
                int resumed, const std::vector<PageNote>& notes) {
  const auto diag = diagnostics_rows(figs);
  const Json diag_table{{"caption", diagnostics_caption}, {"header", diagnostics_header}, {"rows", diag}};
  // report.md
  std::string md = "# The paper's figures, computed again\n\n";
  md += "Herbst, Huthmann & Zippelius, *Dynamics of inelastically colliding spheres with Coulomb friction* (2000), "
        "Figs. 1-10: the theory of the homogeneous cooling state against event-driven simulations and DSMC. "
        "Made by `roughcool paper` (docs/paper.md).\n\n";
  md += "## Verdicts\n\n";
  for (const auto& n : notes) md += (n.caveat ? "**Caveat: " + n.text + "**" : n.text) + "\n\n";
  md += "| figure | shows | compared | verdict | by | MD vs DSMC | why | paper |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& f : figs)
    md += fmt::format("| {} | {} | {} | **{}** | {} | {} | {} | {} |\n", f.figure, md_cell(f.title),
                      md_cell(f.compared), f.verdict, md_cell(sigma_text(f)), md_cell(md_vs_dsmc_text(f)),
                      md_cell(f.why.empty() ? "-" : f.why), md_cell(paper_text(f)));
  md += "\n";
  if (!diag.empty()) md += "## The event-driven snapshots\n\n" + md_table(diag_table);
  for (const auto& f : figs) {
    md += fmt::format("## Fig. {}: {}\n\n", f.figure, f.title);
    md += fmt::format("Verdict: **{}** ({}); {}.\n\n", f.verdict, sigma_text(f), f.quantity);
    for (const auto& img : f.images) md += fmt::format("![Fig. {}]({})\n\n", f.figure, img);
    for (const auto& n : f.notes) md += n + "\n\n";
    for (const auto& t : f.tables) md += md_table(t);
  }
  md += "## Provenance\n\n```\n" + meta.lines() + "```\n";
  md += fmt::format("\n{:.0f} s of computing{}.\n", seconds,
                    resumed > 0 ? fmt::format(" ({} figures taken from the interrupted run)", resumed) : "");
  write_file_atomically((dir / "report.md").string(), md);

  // index.html: the same, images beside it.
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                  "<title>roughcool paper: Figs. 1-10</title>\n<style>body{font-family:sans-serif;max-width:1250px;"
                  "margin:auto;padding:1em}table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;"
                  "padding:2px 6px;font-size:90%}.agrees{background:#dfd}.differs{background:#fdd}.undetermined{background:#eee}img{max-width:100%;"
                  "border:1px solid #ddd}pre{font-size:80%;white-space:pre-wrap}.caveat{background:#ffd;padding:4px}</style></head><body>\n";
  h += "<h1>The paper's figures, computed again</h1>\n<p>Herbst, Huthmann &amp; Zippelius, <i>Dynamics of "
       "inelastically colliding spheres with Coulomb friction</i> (2000), Figs. 1-10: the theory of the "
       "homogeneous cooling state against event-driven simulations and DSMC. Made by <code>roughcool paper</code>.</p>\n";
  h += "<h2 id=\"verdicts\">Verdicts</h2>\n";
  for (const auto& n : notes)
    h += n.caveat ? "<p class=\"caveat\"><b>Caveat:</b> " + html_escape(n.text) + "</p>\n"
                  : "<p>" + html_escape(n.text) + "</p>\n";
  h += "<table><tr><th>figure</th><th>shows</th><th>compared</th><th>verdict</th>"
       "<th>by</th><th>MD vs DSMC</th><th>why</th><th>paper</th></tr>\n";
  for (const auto& f : figs)
    h += fmt::format("<tr><td><a href=\"#fig{}\">{}</a></td><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td>{}</td>"
                     "<td class=\"{}\">{}</td><td>{}</td><td>{}</td></tr>\n",
                     f.figure, f.figure, html_escape(f.title), html_escape(f.compared), f.verdict, f.verdict,
                     html_escape(sigma_text(f)), f.md_vs_dsmc, html_escape(md_vs_dsmc_text(f)),
                     html_escape(f.why.empty() ? "-" : f.why), html_escape(paper_text(f)));
  h += "</table>\n";
  if (!diag.empty()) h += "<h2 id=\"snapshots\">The event-driven snapshots</h2>\n" + html_table(diag_table);
  for (const auto& f : figs) {
    h += fmt::format("<h2 id=\"fig{}\">Fig. {}: {}</h2>\n", f.figure, f.figure, html_escape(f.title));
    h += fmt::format("<p>Verdict: <b class=\"{}\">{}</b> ({}); {}.</p>\n", f.verdict, f.verdict,
                     html_escape(sigma_text(f)), html_escape(f.quantity));
    for (const auto& img : f.images)
      h += fmt::format("<p><img src=\"{}\" alt=\"Fig. {}\"></p>\n", html_escape(img), f.figure);
    for (const auto& n : f.notes) h += fmt::format("<p>{}</p>\n", html_escape(n));
    for (const auto& t : f.tables) h += html_table(t);
  }
  h += "<h2>Provenance</h2>\n<pre>" + html_escape(meta.lines()) + "</pre>\n</body></html>\n";
  write_file_atomically((dir / "index.html").string(), h);
}

}  // namespace

std::vector<PageNote> Paper::page_notes(bool drawn) const {
  const double phi = paper_packing_fraction(c_.density);
  std::vector<PageNote> notes{
      {false, fmt::format("Packing fraction of the event-driven runs: phi = {}, {}. DSMC: {}.", phi,
                          describe_packing_fraction(phi), sim::dsmc_packing_fraction_note)},
      {!sigma_reliable(), sigma_note()}};
  if (!drawn)
    notes.push_back({true, fmt::format("{}: no figure is drawn on this page. Each figure's gnuplot script (figNN.gp, "
                                       "with its data) is in this directory; gnuplot figNN.gp draws figNN.png.",
                                       c_.plots ? "gnuplot was not found" : "The plots were skipped as asked")});
  return notes;
}

void Paper::run(const PaperProgress& progress) {
  const fs::path dir(c_.out_dir);
  create_output_directory(c_.out_dir);
  write_file_atomically((dir / run_file).string(), provenance().fields().dump(1) + "\n");
  const auto t0 = std::chrono::steady_clock::now();
  detail::FigureContext ctx{c_, replicas(), dir, progress, c_.plots && gnuplot_available()};
  figures_.clear();
  resumed_ = 0;
  for (int k = 1; k <= 10; ++k) {
    const fs::path kept = dir / fmt::format("fig{:02d}.json", k);
    if (fs::exists(kept)) {
      try {
        std::ifstream in(kept);
        std::stringstream ss;
        ss << in.rdbuf();
        figures_.push_back(figure_from_json(Json::parse(ss.str())));
        ++resumed_;
        if (progress) progress(fmt::format("fig. {}: kept from the earlier run", k));
        continue;
      } catch (const std::exception&) {
        // a damaged file of an interrupted run: computed again
      }
    }
    if (progress) progress(fmt::format("fig. {}: computing", k));
    FigureResult f = detail::compute_figure(k, ctx);
    write_file_atomically(kept.string(), to_json(f).dump(1) + "\n");
    figures_.push_back(std::move(f));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_page(dir, figures_, provenance(), seconds, resumed_, page_notes(ctx.plots));
  write_file_atomically((dir / "paper.json").string(), json().dump(1) + "\n");
  if (progress) progress(fmt::format("wrote {}/index.html and {}/report.md", c_.out_dir, c_.out_dir));
}

}  // namespace roughcool::compare
