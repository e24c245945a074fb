// roughcool phase: the phase lines mu1(eps) and mu2(eps) at fixed beta0 (Fig. 4), or mu1(beta0) at fixed eps; with
// --escape, the tail theory at points of the rough phase (where a sample of N spheres overtakes its bulk).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <thread>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "plot_output.hpp"
#include "roughcool/compare/report.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/phase_boundary.hpp"
#include "roughcool/theory/tagged_spinner.hpp"

namespace roughcool::app {
namespace {

struct PhaseArgs : CommandArgs {
  ContinuationParameter vary = ContinuationParameter::eps;
  MaterialOptions material;  ///< beta0 (line in eps), eps (line in beta0), q
  double eps_min = 0.0, eps_max = 1.0;
  double beta0_min = -0.99, beta0_max = 1.0;
  int points = 101;
  bool escape = false;
  double size = 1e6;  ///< --N
  double mu_max = 1.2;
  int mu_points = 12;
  OutputOptions output;
  PlotOptions plot;
};

void add_phase_options(CLI::App& c, PhaseArgs& a) {
  add_enum_option(c, "--vary", a.vary, "eps: line mu1(eps) at fixed --beta0 (Fig. 4); beta0: mu1(beta0) at fixed --eps");
  a.material.add_to(c, material_eps | material_beta0 | material_q);
  c.add_option("--beta0-min", a.beta0_min, "smallest beta0, in (-1, 1] (--vary beta0)")->capture_default_str();
  c.add_option("--beta0-max", a.beta0_max, "largest beta0, in (-1, 1], > beta0-min (--vary beta0)")
      ->capture_default_str();
  c.add_option("--points", a.points, "number of eps values, evenly spaced, >= 2")
      ->transform(count_in_range("points", 2, 1e6))
      ->capture_default_str();
  c.add_option("--eps-min", a.eps_min, "smallest eps, in [0, 1] (--vary eps)")->capture_default_str();
  c.add_option("--eps-max", a.eps_max, "largest eps, in [0, 1], > eps-min (--vary eps)")->capture_default_str();
  c.add_flag("--escape", a.escape,
             "also the fast-spinner tail (roughcool tail, docs/tail.md) at points of the rough phase: one row per "
             "point and mu of the --mu-points grid above its mu2, and mu = inf; about 0.25 s of processor time per row, "
             "the rows shared among the cores");
  c.add_option("--N", a.size,
               "sample size for the crossover time of --escape (a typical sample of N spheres), in [1, 1e15]")
      ->capture_default_str();
  c.add_option("--mu-max", a.mu_max, "--escape: largest mu of the grid mu = mu-max j / mu-points, j = 1 .. mu-points, "
               "in (0, 1e6]")->capture_default_str();
  c.add_option("--mu-points", a.mu_points, "--escape: number of mu values of the grid, in [1, 1000]")
      ->transform(count_in_range("mu-points", 1, 1000))
      ->capture_default_str();
  a.output.add_to(c);
  a.plot.add_to(c, "the phase diagram (mu1 and mu2, Fig. 4; with --escape the rough-phase points marked by what the "
                   "tail theory predicts, crossover times written beside them)");
}

// Each mode has its own options; one of the other mode would be ignored.
void refuse_options_of_other_mode(const PhaseArgs& a) {
  const bool vary_eps = a.vary == ContinuationParameter::eps;
  for (const char* flag : {"--eps", "--beta0-min", "--beta0-max", "--beta0", "--eps-min", "--eps-max"}) {
    const std::string_view f = flag;
    const bool for_eps_line = f == "--beta0" || f == "--eps-min" || f == "--eps-max";
    if (a.was_given(flag) && for_eps_line != vary_eps)
      throw InputError(fmt::format("{} is used with --vary {} only, not with --vary {}", flag,
                                   for_eps_line ? "eps" : "beta0", vary_eps ? "eps" : "beta0"));
  }
  if (!a.escape)
    for (const char* flag : {"--N", "--mu-max", "--mu-points"})
      if (a.was_given(flag)) throw InputError(fmt::format("{} is used with --escape only", flag));
}

// The columns of --escape: one row per point of the rough phase. Values that do not exist are written as documented
// in the metadata's missing_value (never NaN).
TableResult escape_table(const std::vector<FoldPoint>& line, const PhaseArgs& a, const std::string& x) {
  require_range("mu-max", a.mu_max, 1e-300, 1e6, "(0, 1e6]");
  require_range("N", a.size, 1.0, 1e15, "[1, 1e15]");
  std::vector<double> mus(a.mu_points);
  for (int j = 0; j < a.mu_points; ++j) mus[j] = a.mu_max * (j + 1) / a.mu_points;
  const std::size_t n = rough_phase_escape_points(line, mus);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  announce_long_work("phase", fmt::format("--escape: the tail theory at {} points, about 0.25 s of processor time each, "
                                          "on {}", n, cores == 1 ? std::string("one core") : fmt::format("{} cores", cores)),
                     0.25 * static_cast<double>(n) / cores);
  const auto points = rough_phase_escape(line, mus, a.size);
  TableResult r{{}, Provenance::for_command("phase")};
  r.table.columns = {x, "mu1", "mu2", "mu", "escapes", "threshold", "escape_fraction", "expected_escapees",
                     "crossover_tau_N", "crossover_tau_infinite", "intermediate_asymptote"};
  const double inf = std::numeric_limits<double>::infinity();
  for (const EscapePoint& e : points) {
    const TailTheory& t = e.tail;
    const SampleCrossover* s = t.samples.empty() ? nullptr : &t.samples.front();
    r.table.rows.push_back({x == "eps" ? e.eps : e.beta0, e.mu1, e.mu2, e.mu,
                            t.escapes ? (*t.escapes ? 1.0 : 0.0) : -1.0, t.threshold.value_or(inf),
                            t.escape_fraction, s ? s->expected_escapees : 0.0,
                            s && s->crossover_tau ? *s->crossover_tau : inf, t.crossover_tau.value_or(inf),
                            e.intermediate_asymptote() ? 1.0 : 0.0});
  }
  set_escape_provenance(r.meta, a.size, a.mu_max, a.mu_points);
  return r;
}

std::vector<double> even_grid(double lo, double hi, int points) {
  std::vector<double> g(points);
  for (int i = 0; i < points; ++i) g[i] = i + 1 == points ? hi : lo + (hi - lo) * i / (points - 1);
  return g;
}

TableResult run_phase(const PhaseArgs& a) {
  refuse_options_of_other_mode(a);
  a.plot.check();
  const Material& m = a.material.m;
  TableResult r{{}, Provenance::for_command("phase")};
  if (a.vary == ContinuationParameter::eps) {
    require_range("eps-min", a.eps_min, 0.0, 1.0, "[0, 1]");
    require_range("eps-max", a.eps_max, 0.0, 1.0, "[0, 1]");
    if (!(a.eps_max > a.eps_min)) throw InvalidParameter("eps-max", "> eps-min", a.eps_max);
    const auto line = phase_line(m.beta0, even_grid(a.eps_min, a.eps_max, a.points), m.q);
    if (a.escape) r = escape_table(line, a, "eps");
    r.meta.set("vary", "eps").set("beta0", m.beta0).set("eps_min", a.eps_min).set("eps_max", a.eps_max);
    if (!a.escape) {
      r.table.columns = {"eps", "mu1", "mu2"};
      for (const auto& p : line) r.table.rows.push_back({p.eps, p.mu1, p.mu2});
    }
  } else {
    if (!(a.beta0_min > -1.0 && a.beta0_min <= 1.0)) throw InvalidParameter("beta0-min", "(-1, 1]", a.beta0_min);
    if (!(a.beta0_max > -1.0 && a.beta0_max <= 1.0)) throw InvalidParameter("beta0-max", "(-1, 1]", a.beta0_max);
    if (!(a.beta0_max > a.beta0_min)) throw InvalidParameter("beta0-max", "> beta0-min", a.beta0_max);
    const auto line = phase_line_beta0(m.eps, even_grid(a.beta0_min, a.beta0_max, a.points), m.q);
    if (a.escape) r = escape_table(line, a, "beta0");
    r.meta.set("vary", "beta0").set("eps", m.eps).set("beta0_min", a.beta0_min).set("beta0_max", a.beta0_max);
    if (!a.escape) {
      r.table.columns = {"beta0", "mu1", "mu2"};
      for (const auto& p : line) r.table.rows.push_back({p.beta0, p.mu1, p.mu2});
    }
  }
  r.meta.set("q", m.q).set("points", a.points)
      .set("model", "mu1: fold of Eq. (23) (f = df/dx = 0); mu2: Eq. (27)")
      .set("method", "pseudo-arclength continuation in (log alpha, log mu, parameter) + Newton at each point")
      .set("tolerance", FoldOptions{}.rel_tol)
      .set("seed", nullptr)
      .set("note", "at eps = 1 mu1 = mu2 = 0 (the fold has moved to x = inf)");
  return r;
}

// --escape: the rough-phase points at finite mu in three sets (a typical sample of N overtakes its bulk, with the
// crossover time written beside it; the tail escapes but such a sample holds no escapee; no escape).
void add_escape_points(compare::Plot& p, compare::Panel& panel, const Table& t, const PhaseArgs& a) {
  using namespace compare;
  PlotData sets[3] = {{{"x", "mu"}, {}}, {{"x", "mu"}, {}}, {{"x", "mu"}, {}}};
  std::vector<PlotLabel> times;
  for (const auto& row : t.rows) {
    if (!std::isfinite(row[3])) continue;  // mu = inf has no place on the axis
    const int set = row[10] == 1.0 ? 0 : row[4] == 1.0 ? 1 : 2;
    sets[set].rows.push_back({row[0], row[3]});
    if (set == 0) {
      const int e = static_cast<int>(std::floor(std::log10(row[8])));
      const double mant = std::round(row[8] / std::pow(10.0, e));
      // Above the point: "8e6" (1.5e6 is written 2e6: the time is an estimate, docs/tail.md).
      times.push_back({row[0], row[3] + 0.035 * a.mu_max, mant >= 10 ? fmt::format("1e{}", e + 1)
                                                                      : fmt::format("{:.0f}e{}", mant, e)});
    }
  }
  const char* titles[3] = {"escape: a sample of N overtakes its bulk at the tau written",
                           "escape, but no escapee in a typical sample of N", "no escape"};
  const int colours[3] = {7, 3, 4};
  for (int k = 0; k < 3; ++k) {
    if (sets[k].rows.empty()) continue;
    p.data.push_back(sets[k]);
    panel.curves.push_back({p.data.size() - 1, 1, 2, 0, CurveStyle::points,
                            k == 0 ? fmt::format("{} (N = {:g})", titles[k], a.size) : titles[k], colours[k]});
  }
  // Beside the points only when they are few enough to be read.
  if (times.size() <= 60) panel.labels.insert(panel.labels.end(), times.begin(), times.end());
}

// Fig. 4: the two lines, the three phases named between them, and (on the line in eps) the paper's simulated
// scenes whose beta0 is the line's.
compare::Plot phase_plot(const TableResult& r, const PhaseArgs& a) {
  using namespace compare;
  const bool vary_eps = a.vary == ContinuationParameter::eps;
  const std::string x = vary_eps ? "eps" : "beta0";
  Plot p;
  p.title = vary_eps ? fmt::format("Phase diagram (Fig. 4): beta0 = {}, q = {}", a.material.m.beta0, a.material.m.q)
                     : fmt::format("Phase lines against beta0: eps = {}, q = {}", a.material.m.eps, a.material.m.q);
  p.provenance = r.meta;
  // The lines: the table itself, or with --escape its (x, mu1, mu2) once per point of the line.
  Table lines{{x, "mu1", "mu2"}, {}};
  for (const auto& row : r.table.rows)
    if (lines.rows.empty() || lines.rows.back()[0] != row[0]) lines.rows.push_back({row[0], row[1], row[2]});
  p.data = {plot_data(lines)};
  Panel panel{"", x, "mu", AxisScale::linear, AxisScale::linear};
  panel.key = "top right";
  panel.curves = {{0, 1, 2, 0, CurveStyle::lines, "mu1 (fold of Eq. 23)", 1},
                  {0, 1, 3, 0, CurveStyle::lines, "mu2 (Eq. 27)", 2, 2}};
  double top = 0;
  for (const auto& row : lines.rows) top = std::max({top, row[1], row[2]});
  if (a.escape) top = std::max(top, a.mu_max);
  // The phases are named in the middle of the x range, below mu1, between the lines and above mu2.
  const auto& mid = lines.rows[lines.rows.size() / 2];
  PlotData scenes{{x, "mu"}, {}};
  if (vary_eps)
    for (const auto& entry : EnumNames<Scene>::table) {
      const Material m = scene_material(entry.value);
      // The lines are those without a floor: the Fig. 10 scene (beta_min > -1) has no place on them.
      if (m.beta_min > -1.0 || m.beta0 != a.material.m.beta0 || m.eps < a.eps_min || m.eps > a.eps_max) continue;
      scenes.rows.push_back({m.eps, m.mu});
      top = std::max(top, m.mu);
      panel.labels.push_back({m.eps, m.mu + 0.04 * top, fmt::format("{} scene", entry.name)});
    }
  panel.y_min = 0;
  // With --escape the key needs the room above the highest row of points.
  panel.y_max = top > 0 ? (a.escape ? 1.5 : 1.25) * top : 1.0;
  panel.labels.push_back({mid[0], 0.5 * mid[1], "smooth"});
  if (mid[2] - mid[1] > 0.08 * top) panel.labels.push_back({mid[0], 0.5 * (mid[1] + mid[2]), "intermediate"});
  panel.labels.push_back({mid[0], mid[2] + 0.5 * (panel.y_max - mid[2]), "rough"});
  if (!scenes.rows.empty()) {
    p.data.push_back(scenes);
    panel.curves.push_back({1, 1, 2, 0, CurveStyle::points, "the paper's simulated scenes", 7});
  }
  if (a.escape) add_escape_points(p, panel, r.table, a);
  p.panels = {panel};
  return p;
}

void write_phase(const TableResult& r, const PhaseArgs& a) { write_table_and_plot(r, a, phase_plot); }

const RegisterCommand reg = command<PhaseArgs, TableResult>(
    "phase",
    "Phase diagram at fixed beta0 (Fig. 4): columns eps, mu1, mu2. mu < mu1: smooth phase (rotational energy "
    "survives), mu1 < mu < mu2: intermediate (depends on R(0)/T(0)), mu > mu2: rough (constant R/T). mu1 by "
    "pseudo-arclength continuation of the fold of Eq. (23), corrected by Newton at each eps. --escape: one row per "
    "point of the rough phase with the fast-spinner tail there (whether it escapes, the threshold, the crossover time "
    "of a typical sample of --N spheres): where that time is finite the rough phase is only an intermediate "
    "asymptote.",
    add_phase_options, run_phase, write_phase);

}  // namespace
}  // namespace roughcool::app
