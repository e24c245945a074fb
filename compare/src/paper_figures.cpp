// The figures of roughcool paper: theory figures (1, 4-7) checked against an independent route or the paper's
// printed numbers, simulated figures (2, 3, 8, 10) as theory against event-driven MD and DSMC with their
// per-replica spread and spatial diagnostics, and Fig. 9 from the Fig. 8 snapshots (docs/paper.md).
#include "roughcool/compare/paper_figures.hpp"

#include <boost/math/special_functions/gamma.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "roughcool/compare/analyze.hpp"
#include "roughcool/compare/diagnostics.hpp"
#include "roughcool/compare/plot.hpp"
#include "roughcool/compare/report.hpp"
#include "roughcool/sim/dsmc.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/enskog.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/output_file.hpp"
#include "roughcool/theory/phase_boundary.hpp"
#include "roughcool/theory/shear_instability.hpp"
#include "scene_params.hpp"

namespace roughcool::compare::detail {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }
std::string g4(double x) { return std::isfinite(x) ? fmt::format("{:.4g}", x) : std::string("-"); }

Json table(const std::string& caption, std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  return Json{{"caption", caption}, {"header", header}, {"rows", rows}};
}

// Draws `plot` into dir/name (gnuplot's messages appended to dir/gnuplot.log); the image's name when drawn.
std::vector<std::string> draw(const Plot& plot, const FigureContext& ctx, const std::string& name) {
  const std::string png = (ctx.dir / name).string();
  if (!ctx.plots) {
    write_plot_script(plot, png);
    return {};
  }
  try {
    const std::string log = write_plot(plot, png);
    if (!log.empty()) {
      std::FILE* f = std::fopen((ctx.dir / "gnuplot.log").c_str(), "a");
      if (f) {
        std::fputs(log.c_str(), f);
        std::fclose(f);
      }
    }
    return {name};
  } catch (const InputError& e) {
    write_plot_script(plot, png);
    if (ctx.progress) ctx.progress(fmt::format("{}: not drawn: {}", name, e.what()));
    return {};
  }
}

void say(const FigureContext& ctx, const std::string& s) {
  if (ctx.progress) ctx.progress(s);
}

// ---------------------------------------------------------------------------------------------------------------
// Simulated scenes

struct SceneRun {
  SimulatedScene scene;
  std::vector<double> tau;                     ///< the grid of the complete replicas
  std::vector<std::vector<sim::Row>> md, ds;   ///< per replica
  std::vector<double> T_th, R_th;
  std::vector<std::vector<std::string>> md_snapshots;  ///< per replica, in tau order
  int collapsed = 0;
  std::uint64_t collisions = 0, tc_elastic = 0;
  double seconds = 0;
};

SceneSpec spec_of(const SimulatedScene& s) {
  return SceneSpec{s.material, paper_md_N, s.phi, s.tc, s.seed, s.tau_max, s.snapshot_tau, s.dsmc_N};
}
sim::Params md_params(const SimulatedScene& s) { return detail::md_params(spec_of(s)); }
sim::RunOptions md_options(const SimulatedScene& s, const fs::path& dir) { return detail::md_options(spec_of(s), dir.string()); }
sim::DsmcParams ds_params(const SimulatedScene& s) { return dsmc_params(spec_of(s)); }

SceneRun run_scene(const SimulatedScene& s, const FigureContext& ctx) {
  SceneRun r;
  r.scene = s;
  const fs::path base = ctx.dir / "runs" / s.name;
  std::error_code ec;
  fs::remove_all(base, ec);  // an interrupted run's partial files
  const auto t0 = std::chrono::steady_clock::now();
  say(ctx, fmt::format("  {}: event-driven MD, {} replicas of N = {} to tau = {:g}{}", s.label, s.replicas,
                       paper_md_N, s.tau_max, s.tc > 0 ? fmt::format(", t_c = {:g}", s.tc) : std::string()));
  create_output_directory((base / "md").string());
  std::vector<sim::SimRunResult> md;
  try {
    md = sim::run_replicas(md_params(s), md_options(s, base / "md"), s.replicas, ctx.config.threads);
  } catch (const sim::RunCollapsed& e) {
    md = e.results();
  }
  say(ctx, fmt::format("  {}: DSMC, {} replicas of N = {}", s.label, s.dsmc_replicas, s.dsmc_N));
  sim::RunOptions od = md_options(s, base / "dsmc");
  od.snapshot_tau = {s.tau_max};
  create_output_directory(od.dir);
  const auto ds = sim::run_dsmc_replicas(ds_params(s), od, s.dsmc_replicas, ctx.config.threads);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& x : md) {
    r.collisions += x.collisions;
    r.tc_elastic += x.tc_elastic;
    if (x.stopped_by != sim::RunResult::StoppedBy::tau_max) {
      ++r.collapsed;
      continue;
    }
    r.md.push_back(x.rows);
    r.md_snapshots.push_back(x.snapshots);
  }
  for (const auto& x : ds) r.ds.push_back(x.rows);
  if (r.md.empty()) throw SolverFailure(fmt::format("{}: every event-driven replica collapsed", s.label));
  for (const auto& row : r.md.front()) r.tau.push_back(row.tau);
  CoolingOptions co;
  co.rtol = 1e-10;
  const auto th = cool(s.material, 1.0, 0.0, r.tau, co);
  for (const auto& p : th.points) {
    r.T_th.push_back(p.T);
    r.R_th.push_back(p.R);
  }
  say(ctx, fmt::format("  {}: done in {:.1f} s ({} collisions{})", s.label, r.seconds, r.collisions,
                       r.collapsed ? fmt::format(", {} replicas collapsed", r.collapsed) : std::string()));
  return r;
}

// Per-replica ratios of T (what = 0) or R (1) to the theory at grid index i.
std::vector<double> ratios(const std::vector<std::vector<sim::Row>>& runs, const SceneRun& r, std::size_t i, int what) {
  std::vector<double> x;
  for (const auto& rows : runs) {
    if (i >= rows.size()) continue;
    const double th = what == 0 ? r.T_th[i] : r.R_th[i];
    x.push_back((what == 0 ? rows[i].T : rows[i].R) / th);
  }
  return x;
}

std::vector<double> values(const std::vector<std::vector<sim::Row>>& runs, std::size_t i, int what) {
  std::vector<double> x;
  for (const auto& rows : runs)
    if (i < rows.size()) x.push_back(what == 0 ? rows[i].T : rows[i].R);
  return x;
}

FinalDiagnostics diagnose(const SceneRun& r) {
  std::vector<std::string> last;
  for (const auto& snaps : r.md_snapshots)
    if (!snaps.empty()) last.push_back(snaps.back());
  FinalDiagnostics d = diagnose_snapshots(last);
  d.box = box_shear_stability(r.scene.material, paper_md_N, r.scene.phi);
  return d;
}

// Theory against MD (and DSMC) of one quantity at the end of a scene, each judged by the verdict rule with the
// degrees of freedom of its spread.
struct QuantityCheck {
  std::string name;        ///< "T" or "R"
  Estimate md, ds;         ///< MD/theory and DSMC/theory; log: tail-dominated
  double z_md = 0, z_ds = 0, z_md_ds = 0;
  double dof_md_ds = 0;    ///< md_vs_dsmc_dof
  std::string verdict() const { return paper_verdict(z_md, md.dof()); }
  std::string verdict_dsmc() const { return paper_verdict(z_ds, ds.dof()); }
  std::string verdict_md_dsmc() const { return paper_verdict(z_md_ds, dof_md_ds); }
};

// How bad a verdict is: agrees < undetermined < differs.
int severity(const std::string& v) { return v == verdict_differs ? 2 : v == verdict_undetermined ? 1 : 0; }

// The worst of several verdicts with their sigma (ties: the larger sigma).
struct Worst {
  std::string verdict = verdict_agrees;
  double sigma = 0, dof = nan;
  std::string what;
  bool seen = false;
  void add(const std::string& v, double z, double df, const std::string& w) {
    const int a = severity(v), b = severity(verdict);
    if (seen && (a < b || (a == b && !(z > sigma)))) return;
    verdict = v;
    sigma = z;
    dof = df;
    what = w;
    seen = true;
  }
};

QuantityCheck check_quantity(const SceneRun& r, int what, bool median) {
  const std::size_t i = r.tau.size() - 1;
  QuantityCheck q;
  q.name = what == 0 ? "T" : "R";
  q.md = estimate(ratios(r.md, r, i, what), median);
  q.ds = estimate(ratios(r.ds, r, i, what), median);
  q.z_md = q.md.sigmas_from(1.0);
  q.z_ds = q.ds.sigmas_from(1.0);
  q.z_md_ds = q.md.sigmas_from(q.ds);
  q.dof_md_ds = md_vs_dsmc_dof(q.md, q.ds);
  return q;
}

// The collision rate over Enskog's of each replica of MD and of DSMC (enskog_rate_ratio), and MD's over DSMC's.
struct RateCheck {
  Estimate md, ds;
  double ratio = nan, ratio_se = nan, z = nan;  ///< md / ds, its standard error, |ratio - 1| / se
  std::string text() const {
    return fmt::format("collisions per particle per unit tau over Enskog's (3/4) sqrt(T): MD {}, DSMC {}, MD/DSMC "
                       "= {:.4f} ± {:.4f} ({:.1f} σ)",
                       md.text(), ds.text(), ratio, ratio_se, z);
  }
};

RateCheck rate_check(const SceneRun& r) {
  RateCheck c;
  std::vector<double> m, d;
  for (const auto& rows : r.md) m.push_back(enskog_rate_ratio(rows));
  for (const auto& rows : r.ds) d.push_back(enskog_rate_ratio(rows));
  c.md = estimate(m, false);
  c.ds = estimate(d, false);
  c.ratio = c.md.value / c.ds.value;
  c.ratio_se = c.ratio * std::hypot(c.md.spread / c.md.value, c.ds.spread / c.ds.value);
  c.z = sigmas(c.ratio, 1.0, c.ratio_se);
  return c;
}

Json rate_details(const RateCheck& c) {
  return Json{{"md", number(c.md.value)}, {"md_se", number(c.md.spread)}, {"dsmc", number(c.ds.value)},
              {"dsmc_se", number(c.ds.spread)}, {"md_over_dsmc", number(c.ratio)},
              {"md_over_dsmc_se", number(c.ratio_se)}, {"sigma", number(c.z)}};
}

// One reason of a difference: its name, the quantity it is about and its numbers.
struct Why {
  std::string reason, label, text;
};

// The reasons of the differences of `qs` (from the theory, and of MD from DSMC), each from a measured diagnostic,
// appended to `whys`. A difference no diagnostic accounts for is "unexplained", with what was measured.
void explain(std::vector<Why>& whys, const std::vector<QuantityCheck>& qs, const FinalDiagnostics& d,
             const RateCheck& rate, const std::string& scene) {
  const auto add = [&](const std::string& reason, const std::string& label, const std::string& text) {
    whys.push_back({reason, label, text});
  };
  const int M = static_cast<int>(d.md.size());
  for (const auto& q : qs) {
    const std::string v = q.verdict();
    const std::string label = scene.empty() ? q.name : fmt::format("{} ({})", q.name, scene);
    const bool md_ds_differs = q.verdict_md_dsmc() == verdict_differs;
    const bool space = md_ds_differs && d.homogeneous < M;
    if (v != verdict_agrees) {
      bool explained = false;
      if (v == verdict_undetermined) {
        add("too few replicas", label,
            fmt::format("too few replicas: {} MD/theory = {} is {:.1f} σ from 1, above 3 σ but within Student's t "
                        "critical value {:.3g} σ for {} replicas (MD/DSMC {:.1f} σ; {} of {} replicas homogeneous, "
                        "flow energy fraction {})",
                        label, q.md.text(), q.z_md, paper_differs_critical(q.md.dof()), q.md.n, q.z_md_ds,
                        d.homogeneous, M, g4(d.flow.median)));
        explained = true;
      }
      if (q.verdict_dsmc() == verdict_differs && (q.ds.value - 1.0) * (q.md.value - 1.0) > 0) {
        add("closure", label,
            fmt::format("closure: {} DSMC/theory = {} ({:.1f} σ, {} replicas), the same way as MD ({}, {:.1f} σ)",
                        label, q.ds.text(), q.z_ds, q.ds.n, q.md.text(), q.z_md));
        explained = true;
      }
      if (q.name == "R" && d.fast_share.median > paper_tail_share) {
        add("tail", label, fmt::format("tail: fast spinners hold {} of E_rot (median over replicas)", g4(d.fast_share.median)));
        explained = true;
      }
      if (!explained && !space)
        add("unexplained", label,
            fmt::format("{}: no measured diagnostic accounts for it (DSMC {:.1f} σ from theory, MD/DSMC {:.1f} σ, "
                        "{} of {} replicas homogeneous, fast spinners {} of E_rot)",
                        label, q.z_ds, q.z_md_ds, d.homogeneous, M, g4(d.fast_share.median)));
    }
    if (!md_ds_differs) continue;
    // MD differs from DSMC: what of MD's own is measured.
    if (space)
      add("space", label,
          fmt::format("space: {} MD/DSMC differ by {:.1f} σ; {} of {} replicas inhomogeneous ({}; flow "
                      "energy fraction {})",
                      label, q.z_md_ds, M - d.homogeneous, M,
                      d.inhomogeneous_by.empty() ? std::string("-") : fmt::format("{}", fmt::join(d.inhomogeneous_by, ", ")),
                      g4(d.flow.median)));
    const double gap = q.md.value / q.ds.value;
    const double gap_se = q.md.log ? nan : gap * std::hypot(q.md.spread / q.md.value, q.ds.spread / q.ds.value);
    // In the Haff regime T falls as 1/(rate tau)^2, so a rate lower by a factor k leaves T higher by 1/k^2; the
    // flow energy the temperature about the global mean counts as heat raises it by 1/(1 - flow energy fraction).
    const double flow = std::isfinite(d.flow.median) ? d.flow.median : 0.0;
    const double predicted = 1.0 / (rate.ratio * rate.ratio) / (1.0 - flow);
    const bool rate_differs = rate.z > paper_agree_sigma;
    if (q.name == "T" && rate_differs && (predicted - 1.0) * (gap - 1.0) > 0) {
      const double residual = sigmas(gap, predicted, gap_se);
      add("collision rate", label,
          fmt::format("collision rate: {} MD/DSMC = {:.4f} ± {:.4f} ({:.1f} σ); {}, which makes T_MD/T_DSMC = "
                      "(DSMC/MD)^2 = {:.4f}, and with the flow energy fraction {} counted as heat {:.4f}: {:.1f} σ "
                      "from the measured ratio{}",
                      label, gap, gap_se, q.z_md_ds, rate.text(), 1.0 / (rate.ratio * rate.ratio), g4(flow),
                      predicted, residual,
                      residual > paper_agree_sigma ? " (the rest is unexplained)" : ""));
      if (residual > paper_agree_sigma) whys.back().reason = "collision rate, partly";
    } else if (!space) {
      add("unexplained", label,
          fmt::format("unexplained: {} MD/DSMC = {} (MD {}, DSMC {}; {:.1f} σ, critical {:.3g}); measured: {} of {} "
                      "replicas homogeneous (flow energy fraction {}), fast spinners {} of E_rot, {}",
                      label, q.md.log ? fmt::format("{:.4g}", gap) : fmt::format("{:.4f} ± {:.4f}", gap, gap_se),
                      q.md.text(), q.ds.text(), q.z_md_ds, paper_differs_critical(q.dof_md_ds), d.homogeneous, M,
                      g4(d.flow.median), g4(d.fast_share.median), rate.text()));
    }
  }
}

// The figure's reasons and why from `whys`: a one-line summary (each reason with the quantities it is about)
// first, then the details with their numbers.
void set_why(FigureResult& f, const std::vector<Why>& whys) {
  std::vector<std::pair<std::string, std::vector<std::string>>> by;
  for (const auto& w : whys) {
    const std::string name = w.reason == "collision rate, partly" ? "collision rate" : w.reason;
    if (std::find(f.reasons.begin(), f.reasons.end(), name) == f.reasons.end()) f.reasons.push_back(name);
    if (w.reason == "collision rate, partly" &&
        std::find(f.reasons.begin(), f.reasons.end(), "unexplained") == f.reasons.end())
      f.reasons.push_back("unexplained");
    auto it = std::find_if(by.begin(), by.end(), [&](const auto& x) { return x.first == w.reason; });
    if (it == by.end()) by.push_back({w.reason, {}}), it = by.end() - 1;
    if (std::find(it->second.begin(), it->second.end(), w.label) == it->second.end()) it->second.push_back(w.label);
  }
  if (whys.empty()) return;
  std::vector<std::string> summary, details;
  for (const auto& [reason, labels] : by) summary.push_back(fmt::format("{} ({})", reason, fmt::join(labels, ", ")));
  for (const auto& w : whys) details.push_back(w.text);
  f.why = fmt::format("{}. Details: {}", fmt::join(summary, "; "), fmt::join(details, "; "));
}

std::vector<std::string> spatial_row(const std::string& label, const FinalDiagnostics& d) {
  const auto opt = [](const std::optional<double>& x) { return x ? g4(*x) : std::string("-"); };
  const std::string hcs = d.box.L_over_Lc_hcs ? g4(*d.box.L_over_Lc_hcs)
                                              : d.box.why_no_hcs.empty() ? std::string("-") : d.box.why_no_hcs;
  return {label, fmt::format("{:.3g}", d.box.L), opt(d.box.L_over_Lc_start), hcs,
          fmt::format("{} (spread {})", g4(d.flow.median), fmt::format("{:.2g}", d.flow.median_se)),
          fmt::format("{} of {}", d.homogeneous, d.md.size()), g4(d.S_kmin.median), g4(d.local_T.median),
          fmt::format("{} (spread {})", g4(d.fast_share.median), fmt::format("{:.2g}", d.fast_share.median_se)),
          fmt::format("{} of {}", d.lognormal_consistent, d.spin_replicas)};
}

const std::vector<std::string> spatial_header{"scene", "box L (diameters)", "L/L_c start", "L/L_c HCS",
                                              "flow energy fraction (median)", "homogeneous replicas", "S(k_min) (median)",
                                              "T_local/T (median)", "fast-spinner share of E_rot (median)",
                                              "log-normal consistent (KS, 5 %)"};

Json spatial_details(const FinalDiagnostics& d) {
  Json h = Json::array();
  for (const auto& a : d.md)
    h.push_back(a.spatial ? Json(a.spatial->homogeneous) : Json(nullptr));
  return Json{{"box_L", d.box.L},
              {"L_over_Lc_start", d.box.L_over_Lc_start ? Json(*d.box.L_over_Lc_start) : Json(nullptr)},
              {"L_over_Lc_hcs", d.box.L_over_Lc_hcs ? Json(*d.box.L_over_Lc_hcs) : Json(nullptr)},
              {"L_over_Lc_hcs_note", d.box.L_over_Lc_hcs ? std::string() : d.box.why_no_hcs},
              {"replicas", d.md.size()},
              {"flow_energy_fraction_median", number(d.flow.median)},
              {"flow_energy_fraction_spread", number(d.flow.median_se)},
              {"homogeneous_replicas", d.homogeneous},
              {"homogeneous", h},
              {"inhomogeneous_by", d.inhomogeneous_by},
              {"S_kmin_median", number(d.S_kmin.median)},
              {"local_temperature_ratio_median", number(d.local_T.median)},
              {"fast_spinner_share_median", number(d.fast_share.median)},
              {"fast_spinner_share_spread", number(d.fast_share.median_se)},
              {"lognormal_consistent_replicas", d.lognormal_consistent},
              {"spin_replicas", d.spin_replicas}};
}

Json check_details(const QuantityCheck& q) {
  return Json{{"quantity", q.name + "/theory"}, {"statistic", q.md.statistic()},
              {"md", number(q.md.value)}, {"md_spread", number(q.md.spread)}, {"md_text", q.md.text()},
              {"dsmc", number(q.ds.value)}, {"dsmc_spread", number(q.ds.spread)}, {"dsmc_text", q.ds.text()},
              {"sigma_md", number(q.z_md)}, {"sigma_dsmc", number(q.z_ds)}, {"sigma_md_vs_dsmc", number(q.z_md_ds)},
              {"dof_md", q.md.dof()}, {"dof_dsmc", q.ds.dof()}, {"dof_md_vs_dsmc", number(q.dof_md_ds)},
              {"verdict_md", q.verdict()}, {"verdict_dsmc", q.verdict_dsmc()},
              {"verdict_md_vs_dsmc", q.verdict_md_dsmc()}};
}

// The figure's verdict, sigma and MD-vs-DSMC verdict from its checks (the worst of each); `what` names each check.
// Returns the name of the check that sets the verdict.
std::string judge(FigureResult& f, const std::vector<QuantityCheck>& qs, const std::vector<std::string>& what) {
  Worst th, md_ds;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const QuantityCheck& q = qs[i];
    th.add(q.verdict(), q.z_md, q.md.dof(), what[i]);
    md_ds.add(q.verdict_md_dsmc(), q.z_md_ds, q.dof_md_ds, what[i]);
    if (th.what == what[i] && th.sigma == q.z_md) f.value = q.md.value;
  }
  f.verdict = th.verdict;
  f.sigma = th.sigma;
  f.dof = th.dof;
  f.critical = paper_differs_critical(th.dof);
  f.md_vs_dsmc = md_ds.verdict;
  f.md_vs_dsmc_sigma = md_ds.sigma;
  f.md_vs_dsmc_dof = md_ds.dof;
  f.md_vs_dsmc_critical = paper_differs_critical(md_ds.dof);
  f.md_vs_dsmc_quantity = md_ds.what;
  return th.what;
}

// Local slope d ln y / d ln tau by centred differences on the grid (NaN at the ends and where y <= 0).
std::vector<double> local_slope(const std::vector<double>& tau, const std::vector<double>& y) {
  std::vector<double> s(tau.size(), nan);
  for (std::size_t i = 1; i + 1 < tau.size(); ++i)
    if (tau[i - 1] > 0 && y[i - 1] > 0 && y[i + 1] > 0)
      s[i] = std::log(y[i + 1] / y[i - 1]) / std::log(tau[i + 1] / tau[i - 1]);
  return s;
}

// The per-grid-point central value and its bar over replicas, by the Estimate of the verdict (the geometric median
// where tail-dominated; its bar then reaches up to value times the factor).
void central(const std::vector<std::vector<sim::Row>>& runs, std::size_t n, int what, bool median,
             std::vector<double>& v, std::vector<double>& se) {
  v.assign(n, nan);
  se.assign(n, nan);
  for (std::size_t i = 0; i < n; ++i) {
    const Estimate e = estimate(values(runs, i, what), median);
    if (e.n == 0) continue;
    v[i] = e.value;
    se[i] = e.log ? e.value * (e.spread - 1.0) : e.spread;
  }
}

// The plot of one scene: energies, ratios to the theory, R/T and local slopes.
Plot scene_plot(const SceneRun& r, bool median_R, const std::string& title, const Provenance& meta) {
  const std::size_t n = r.tau.size();
  std::vector<double> Tm, Tms, Rm, Rms, Td, Tds, Rd, Rds;
  central(r.md, n, 0, false, Tm, Tms);
  central(r.md, n, 1, median_R, Rm, Rms);
  central(r.ds, n, 0, false, Td, Tds);
  central(r.ds, n, 1, median_R, Rd, Rds);
  const auto sT = local_slope(r.tau, r.T_th), sR = local_slope(r.tau, r.R_th), mT = local_slope(r.tau, Tm),
             mR = local_slope(r.tau, Rm);
  PlotData d{{"tau", "T_th", "R_th", "T_md", "T_md_se", "R_md", "R_md_se", "T_ds", "R_ds", "T_md_ratio",
              "R_md_ratio", "T_ds_ratio", "R_ds_ratio", "RT_th", "RT_md", "RT_ds", "slope_T_th", "slope_R_th",
              "slope_T_md", "slope_R_md", "T_md_ratio_se", "R_md_ratio_se"},
             {}};
  for (std::size_t i = 0; i < n; ++i) {
    if (!(r.tau[i] > 0)) continue;
    d.rows.push_back({r.tau[i], r.T_th[i], r.R_th[i], Tm[i], Tms[i], Rm[i], Rms[i], Td[i], Rd[i], Tm[i] / r.T_th[i],
                      Rm[i] / r.R_th[i], Td[i] / r.T_th[i], Rd[i] / r.R_th[i], r.R_th[i] / r.T_th[i], Rm[i] / Tm[i],
                      Rd[i] / Td[i], sT[i], sR[i], mT[i], mR[i], Tms[i] / r.T_th[i], Rms[i] / r.R_th[i]});
  }
  Plot p;
  p.title = title;
  p.provenance = meta;
  p.data = {d};
  p.columns = 2;
  const std::string Rs = median_R ? "R MD (geometric median)" : "R MD";
  Panel e{"T and R: theory (lines), MD (bars: standard error over replicas), DSMC", "tau", "T, R", AxisScale::log,
          AxisScale::log};
  e.key = "bottom left";
  e.curves = {{0, 1, 2, 0, CurveStyle::lines, "T theory (Eq. 18)", 1},
              {0, 1, 3, 0, CurveStyle::lines, "R theory", 2},
              {0, 1, 4, 5, CurveStyle::error_bars, "T MD", 1},
              {0, 1, 6, 7, CurveStyle::error_bars, Rs, 2},
              {0, 1, 8, 0, CurveStyle::points, "T DSMC", 3},
              {0, 1, 9, 0, CurveStyle::points, "R DSMC", 4}};
  // Where R is tail-dominated its ratios spread over decades (R MD/theory and R/T grow by orders of magnitude): a
  // log axis, whatever the span of one short run.
  const AxisScale ratio_axis = median_R ? AxisScale::log : AxisScale::automatic;
  Panel q{"simulation / theory", "tau", "ratio to Eq. (18)", AxisScale::log, ratio_axis};
  q.key = "bottom right";  // the early values spread widely (few collisions yet); late ones stay near 1
  q.y_line = 1;
  q.curves = {{0, 1, 10, 21, CurveStyle::error_bars, "T MD", 1}, {0, 1, 11, 22, CurveStyle::error_bars, Rs, 2},
              {0, 1, 12, 0, CurveStyle::points, "T DSMC", 3}, {0, 1, 13, 0, CurveStyle::points, "R DSMC", 4}};
  Panel k{"R/T", "tau", "R/T", AxisScale::log, ratio_axis};
  k.key = "top left";
  k.curves = {{0, 1, 14, 0, CurveStyle::lines, "theory", 1}, {0, 1, 15, 0, CurveStyle::points, "MD", 2},
              {0, 1, 16, 0, CurveStyle::points, "DSMC", 3}};
  Panel s{"local slopes d ln X / d ln tau (Haff: -2)", "tau", "slope", AxisScale::log, AxisScale::linear};
  s.key = "top right";  // the slopes start near 0 and 1 and end at -2: the top right is free
  s.y_line = -2;
  s.curves = {{0, 1, 17, 0, CurveStyle::lines, "T theory", 1}, {0, 1, 18, 0, CurveStyle::lines, "R theory", 2},
              {0, 1, 19, 0, CurveStyle::points, "T MD", 1}, {0, 1, 20, 0, CurveStyle::points, "R MD", 2}};
  p.panels = {e, q, k, s};
  return p;
}

// The table of a scene at each decade of tau.
Json scene_table(const SceneRun& r, bool median_R) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < r.tau.size(); ++i) {
    const double lt = std::log10(r.tau[i]);
    if (!(r.tau[i] >= 1) || std::abs(lt - std::round(lt)) > 1e-9) continue;
    rows.push_back({fmt::format("{:g}", r.tau[i]), g4(r.T_th[i]), estimate(ratios(r.md, r, i, 0), false).text(),
                    estimate(ratios(r.ds, r, i, 0), false).text(), g4(r.R_th[i]),
                    estimate(ratios(r.md, r, i, 1), median_R).text(), estimate(ratios(r.ds, r, i, 1), median_R).text()});
  }
  return table(fmt::format("{}: ratios to the theory (Eq. 18), mean ± standard error over {} replicas{}.", r.scene.label,
                           r.md.size(), median_R ? "; R: the geometric median ×/÷ the factor of its spread (median and spread of ln(R/R_theory), "
                                     "as the verdict: tail-dominated)" : ""),
               {"tau", "T theory", "T MD/theory", "T DSMC/theory", "R theory", "R MD/theory", "R DSMC/theory"}, rows);
}

Provenance scene_provenance(const SimulatedScene& s) {
  Provenance p = Provenance::for_command("paper");
  p.set("scene", s.label).material(s.material).set("N", paper_md_N).set("phi", s.phi)
      .set("phi_reading", describe_packing_fraction(s.phi)).set("tc", s.tc).set("tau_max", s.tau_max)
      .set("replicas", s.replicas).set("seed", s.seed).set("dsmc_N", s.dsmc_N)
      .set("dsmc_replicas", s.dsmc_replicas);
  return p;
}

SimulatedScene scene_of(const FigureContext& ctx, const std::string& name) {
  for (const auto& s : paper_scenes(ctx.config.quick, ctx.replicas, ctx.config.seed, ctx.config.density))
    if (s.name == name) return s;
  throw SolverFailure("paper: no scene " + name);
}

// Figs. 2, 3, 8: theory against MD and DSMC.
FigureResult simulated_figure(int k, const FigureContext& ctx, const std::string& title, const std::string& paper,
                              bool paper_agrees) {
  const SceneRun r = run_scene(scene_of(ctx, fmt::format("fig{:02d}", k)), ctx);
  const FinalDiagnostics d = diagnose(r);
  const bool median_R = d.fast_share.median > paper_median_share;
  const std::vector<QuantityCheck> qs{check_quantity(r, 0, false), check_quantity(r, 1, median_R)};
  FigureResult f;
  f.figure = k;
  f.title = title;
  f.compared = "Eq. (18) against event-driven MD (and DSMC)";
  f.quantity = fmt::format("T/T_theory and R/T_theory at tau = {:g}", r.scene.tau_max);
  f.statistic = median_R ? "T: " + qs[0].md.statistic() + "; R: " + qs[1].md.statistic() : qs[0].md.statistic();
  f.reference = 1.0;
  judge(f, qs, {"T/theory", "R/theory"});
  const RateCheck rate = rate_check(r);
  std::vector<Why> whys;
  explain(whys, qs, d, rate, "");
  set_why(f, whys);
  f.paper_says = paper;
  if (f.verdict == verdict_undetermined)
    f.as_in_paper.reset();
  else
    f.as_in_paper = (f.verdict == verdict_agrees) == paper_agrees;
  const Provenance meta = scene_provenance(r.scene);
  f.images = draw(scene_plot(r, median_R, fmt::format("Fig. {}: {}", k, title), meta), ctx,
                  fmt::format("fig{:02d}.png", k));
  f.notes.push_back(fmt::format(
      "{}: {} event-driven replicas (N = {}, packing fraction {}, {}) and {} DSMC replicas (N = {}), "
      "{:.1f} s, {} collisions{}.",
      r.scene.label, r.md.size(), paper_md_N, r.scene.phi, describe_packing_fraction(r.scene.phi), r.ds.size(),
      r.scene.dsmc_N, r.seconds, r.collisions, r.collapsed ? fmt::format("; {} replicas collapsed", r.collapsed) : ""));
  f.notes.push_back(fmt::format("Collision rate: {} (the whole cooling run; 1 is the Enskog rate with the "
                                "Carnahan-Starling g(sigma) = {:.4f} that tau contains).",
                                rate.text(), carnahan_starling_g(r.scene.phi)));
  f.tables.push_back(scene_table(r, median_R));
  f.tables.push_back(table("Spatial diagnostics of the final MD snapshots (roughcool analyze, grid 4).", spatial_header,
                           {spatial_row(r.scene.label, d)}));
  f.details = Json{{"scene", meta.fields()}, {"checks", Json{check_details(qs[0]), check_details(qs[1])}},
                   {"spatial", spatial_details(d)}, {"collision_rate_over_enskog", rate_details(rate)},
                   {"seconds", r.seconds}, {"collisions", r.collisions},
                   {"collapsed_replicas", r.collapsed}};
  return f;
}

// ---------------------------------------------------------------------------------------------------------------
// Theory figures

// A figure of the theory alone: what it shows, what is compared, on which quantity, and what the paper says.
FigureResult theory_figure(int k, std::string title, std::string compared, std::string quantity, std::string paper) {
  FigureResult f;
  f.figure = k;
  f.title = std::move(title);
  f.compared = std::move(compared);
  f.quantity = std::move(quantity);
  f.paper_says = std::move(paper);
  return f;
}

// Judged by one number with no spread: agrees when value <= tolerance (as the paper), differs otherwise, with the
// reason "unexplained" and `why` formatted with the value.
void tolerance_verdict(FigureResult& f, std::string statistic, double value, double tolerance, std::string_view why) {
  f.statistic = std::move(statistic);
  f.value = value;
  f.reference = 0;
  f.tolerance = tolerance;
  f.verdict = value <= tolerance ? verdict_agrees : verdict_differs;
  f.as_in_paper = f.verdict == verdict_agrees;
  if (f.verdict == verdict_differs) {
    f.reasons = {"unexplained"};
    f.why = fmt::format(fmt::runtime(why), value);
  }
}

// A further check of a theory figure failed: the figure differs (not as the paper), unexplained, and why says what.
void add_difference(FigureResult& f, const std::string& why) {
  f.verdict = verdict_differs;
  f.as_in_paper = false;
  f.reasons.push_back("unexplained");
  if (!f.why.empty()) f.why += "; ";
  f.why += why;
}

// Fig. 1: beta(gamma) of Eq. (7), and the beta the collision rule applies at each angle.
FigureResult figure1(const FigureContext& ctx) {
  const double eps = 0.5, beta0 = 0.5, q = 0.4;
  const std::vector<double> mus{0.05, 0.1, 0.2, 0.5, 1.0, inf};
  PlotData d{{"gamma"}, {}};
  for (double mu : mus) {
    d.columns.push_back(fmt::format("beta(mu={})", mu));
    d.columns.push_back(fmt::format("rule(mu={})", mu));
  }
  double worst = 0;
  const int n = 91;
  for (int i = 0; i < n; ++i) {
    const double gamma = M_PI / 2 + (M_PI / 2) * i / (n - 1);
    std::vector<double> row{gamma};
    for (double mu : mus) {
      // Eq. (7) as printed: beta = min(beta0, -1 + (1+q)/q (1+eps) mu |cot gamma|).
      const double cot = std::abs(std::cos(gamma) / std::sin(gamma));
      const double printed = std::isinf(mu) ? beta0 : std::min(beta0, -1.0 + (1.0 + q) / q * (1.0 + eps) * mu * cot);
      // The rule the simulations use: one collision at this angle, beta from n x g' = -beta n x g.
      double measured = nan;
      if (i > 0 && i + 1 < n) {
        const CollisionRule rule(Material{eps, mu, beta0, -1.0, q});
        const Vec3 nn(0, 0, 1);
        PairState ps{Vec3(std::sin(gamma), 0, std::cos(gamma)), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
        const Vec3 before = nn.cross(contact_velocity(ps, nn, 1.0));
        rule.apply(ps, nn, 1.0);
        const Vec3 after = nn.cross(contact_velocity(ps, nn, 1.0));
        measured = -after.dot(before) / before.squaredNorm();
        worst = std::max(worst, std::abs(measured - printed));
      }
      row.push_back(printed);
      row.push_back(measured);
    }
    d.rows.push_back(row);
  }
  FigureResult f = theory_figure(1, "tangential restitution beta(gamma) for several mu (eps = 0.5, beta0 = 0.5)",
                                 "Eq. (7) against the collision rule of the simulations",
                                 "max |beta_rule - beta_Eq.7| over 89 angles and 6 mu",
                                 "mu -> 0 smooth, mu -> inf constant beta0; sliding for grazing impacts");
  tolerance_verdict(f, "max |difference|", worst, 1e-12, "the collision rule departs from Eq. (7) by {:.3g}");
  Plot p;
  p.title = "Fig. 1: beta(gamma), eps = 0.5, beta0 = 0.5 (lines: Eq. 7; points: the collision rule)";
  p.provenance = Provenance::for_command("paper").set("figure", 1).set("eps", eps).set("beta0", beta0).set("q", q);
  p.data = {d};
  Panel pa{"", "impact angle gamma", "beta"};
  // Every corner has curves under it: the key goes in two rows above beta0 = 0.5, where no curve is.
  pa.key = "top left horizontal maxrows 2";
  pa.y_min = -1.05;
  pa.y_max = 0.85;
  for (std::size_t j = 0; j < mus.size(); ++j) {
    const int c = static_cast<int>(j) + 1;
    pa.curves.push_back({0, 1, 2 + 2 * c - 2, 0, CurveStyle::lines, fmt::format("mu = {}", mus[j]), c});
    pa.curves.push_back({0, 1, 3 + 2 * c - 2, 0, CurveStyle::points, "", c});
  }
  p.panels = {pa};
  f.images = draw(p, ctx, "fig01.png");
  f.notes.push_back("Lines: Eq. (7) written out; points: the beta that one collision of the simulations' rule "
                    "applies at that impact angle, measured from n x g' = -beta n x g.");
  f.details = Json{{"max_abs_difference", worst}, {"mu", Json::array()}};
  for (double mu : mus) f.details["mu"].push_back(json_number(mu));
  return f;
}

// The numbers the paper prints: docs/paper-printed-values.csv, read into this table by the build.
constexpr PrintedValue printed_values[] = {
#include "paper_printed_values.inc"
};

// Compares mu1 and mu2 computed at the (eps, beta0) of a caption with the values the caption prints (those of
// docs/paper-printed-values.csv); one row, the worst |difference|.
double printed_check(int figure, std::vector<std::vector<std::string>>& rows) {
  const PrintedValue& p1 = paper_printed(figure, "mu1");
  const PrintedValue* p2 = find_paper_printed(figure, "mu2");
  const FoldPoint fp = mu1_fold(p1.eps, p1.beta0, 0.4);
  double worst = std::abs(fp.mu1 - p1.value);
  if (p2) worst = std::max(worst, std::abs(mu2(p1.eps) - p2->value));
  rows.push_back({p1.where, fmt::format("{}", p1.eps), fmt::format("{}", p1.beta0), p1.text,
                  fmt::format("{:.7f}", fp.mu1), p2 ? std::string(p2->text) : std::string("-"),
                  fmt::format("{:.7f}", mu2(p1.eps))});
  return worst;
}

const std::vector<std::string> printed_header{"printed in", "eps", "beta0", "mu1: the paper prints",
                                              "mu1 computed", "mu2: the paper prints", "mu2 computed"};
const std::string printed_source = "The paper's printed values: docs/paper-printed-values.csv.";

void printed_verdict(FigureResult& f, double worst) {
  tolerance_verdict(f, "max |difference|", worst, paper_printed_tolerance, "a printed value differs by {:.3g}");
}

FigureResult figure4(const FigureContext& ctx) {
  const double beta0 = 0.5;
  std::vector<double> eps;
  for (int i = 0; i <= 49; ++i) eps.push_back(0.02 * i);
  const auto line = phase_line(beta0, eps, 0.4);
  PlotData d{{"eps", "mu1", "mu2"}, {}};
  for (const auto& p : line) d.rows.push_back({p.eps, p.mu1, p.mu2});
  PlotData marks{{"eps", "mu"}, {{0.9, 0.5}, {0.3, 0.2}}};
  const Phase p2 = asymptotic_state(scene_material(Scene::fig2)).phase,
              p3 = asymptotic_state(scene_material(Scene::fig3)).phase;
  FigureResult f = theory_figure(
      4, "phase lines mu1(eps) and mu2(eps) for beta0 = 0.5, with the Fig. 2 and Fig. 3 parameters",
      "the fold mu1 and Eq. (27) against the paper's printed values; the phases of Figs. 2 and 3",
      "|mu1 - printed| at eps = 0.9, beta0 = 0.5 and |mu2 - printed|",
      fmt::format("Fig. 2 parameters in the rough phase, Fig. 3 in the smooth phase; the paper prints mu1 = {} at "
                  "eps = 0.9 (caption of Fig. 5)",
                  paper_printed(5, "mu1").text));
  std::vector<std::vector<std::string>> rows;
  printed_verdict(f, printed_check(5, rows));
  const bool phases = p2 == Phase::rough && p3 == Phase::smooth;
  if (!phases) add_difference(f, fmt::format("Fig. 2 point is {}, Fig. 3 point is {}", enum_name(p2), enum_name(p3)));
  Plot p;
  p.title = "Fig. 4: transition lines for beta0 = 0.5 (points: Figs. 2 and 3)";
  p.provenance = Provenance::for_command("paper").set("figure", 4).set("beta0", beta0).set("q", 0.4);
  p.data = {d, marks};
  Panel pa{"rough above mu2, intermediate between, smooth below mu1", "eps", "mu"};
  pa.key = "top right";
  pa.curves = {{0, 1, 2, 0, CurveStyle::lines, "mu1 (fold of Eq. 23)", 1},
               {0, 1, 3, 0, CurveStyle::lines, "mu2 (Eq. 27)", 2},
               {1, 1, 2, 0, CurveStyle::points, "Figs. 2 (0.9, 0.5) and 3 (0.3, 0.2)", 3}};
  p.panels = {pa};
  f.images = draw(p, ctx, "fig04.png");
  f.tables.push_back(table("The transition values the paper prints against the computed ones. " + printed_source,
                           printed_header, rows));
  f.notes.push_back(fmt::format("Phase of the Fig. 2 parameters: {}; of the Fig. 3 parameters: {}.", enum_name(p2),
                                enum_name(p3)));
  f.details = Json{{"max_abs_difference", f.value}, {"fig2_phase", std::string(enum_name(p2))}, {"fig3_phase", std::string(enum_name(p3))}};
  return f;
}

FigureResult figure5(const FigureContext& ctx) {
  const double eps = 0.9, beta0 = 0.5;
  const FoldPoint fp = mu1_fold(eps, beta0, 0.4);
  const std::vector<double> mus{0.5 * fp.mu1, fp.mu1, 0.5 * (fp.mu1 + fp.mu2), fp.mu2, 2.0 * fp.mu2};
  PlotData d{{"x"}, {}};
  std::vector<AsymptoticFunction> fs;
  for (double mu : mus) {
    fs.emplace_back(Material{eps, mu, beta0, -1.0, 0.4});
    d.columns.push_back(fmt::format("g(mu={:.4g})", mu));
  }
  for (int i = 0; i < 200; ++i) {
    const double dx = std::exp(std::log(0.01) + (std::log(5.0) - std::log(0.01)) * i / 199.0);
    std::vector<double> row{1.0 + dx};
    for (const auto& F : fs) row.push_back((1.0 + dx) * F.f_alpha(dx * (2.0 + dx)));
    d.rows.push_back(row);
  }
  // The paper: no zero below mu1, two between mu1 and mu2, one above mu2.
  const int expected[] = {0, 2, 1};
  const double probe[] = {mus[0], mus[2], mus[4]};
  std::vector<std::vector<std::string>> zrows;
  bool counts = true;
  for (int i = 0; i < 3; ++i) {
    const auto st = asymptotic_state(Material{eps, probe[i], beta0, -1.0, 0.4});
    counts = counts && static_cast<int>(st.zeros.size()) == expected[i];
    std::string ks;
    for (const auto& z : st.zeros) ks += fmt::format("{}{:.5g}", ks.empty() ? "" : ", ", z.x);
    zrows.push_back({fmt::format("{:.5g}", probe[i]), std::to_string(expected[i]), std::to_string(st.zeros.size()),
                     ks.empty() ? "-" : ks});
  }
  FigureResult f = theory_figure(5, "g(x) = x f(x) of Eq. (23) for several mu (eps = 0.9, beta0 = 0.5)",
                                 "zeros of g and the transition values against the paper's",
                                 fmt::format("|mu1 - {}|, |mu2 - {}| (printed), and the number of zeros below mu1, "
                                             "between, above mu2",
                                             paper_printed(5, "mu1").text, paper_printed(5, "mu2").text),
                                 fmt::format("no zero for mu < mu1, two for mu1 < mu < mu2, one for mu > mu2; the "
                                             "paper prints mu1 = {}, mu2 = {}",
                                             paper_printed(5, "mu1").text, paper_printed(5, "mu2").text));
  std::vector<std::vector<std::string>> rows;
  printed_verdict(f, printed_check(5, rows));
  if (!counts) add_difference(f, "the number of zeros is not 0, 2, 1");
  Plot p;
  p.title = "Fig. 5: g(x) = x f(x), Eq. (23); eps = 0.9, beta0 = 0.5";
  p.provenance = Provenance::for_command("paper").set("figure", 5).set("eps", eps).set("beta0", beta0);
  p.data = {d};
  Panel pa{"zeros of g: stationary ratios R/T = q (x^2 - 1)", "x", "g(x)"};
  pa.key = "bottom right";
  pa.y_line = 0;
  pa.y_min = -1;
  pa.y_max = 1;
  for (std::size_t i = 0; i < mus.size(); ++i)
    pa.curves.push_back({0, 1, static_cast<int>(i) + 2, 0, CurveStyle::lines, d.columns[i + 1], static_cast<int>(i) + 1});
  p.panels = {pa};
  f.images = draw(p, ctx, "fig05.png");
  f.tables.push_back(table("The transition values the paper prints against the computed ones. " + printed_source,
                           printed_header, rows));
  f.tables.push_back(table("Zeros of g.", {"mu", "zeros (paper)", "zeros (computed)", "x of the zeros"}, zrows));
  f.details = Json{{"max_abs_difference", f.value}, {"zero_counts_as_paper", counts}};
  return f;
}

FigureResult figure6(const FigureContext& ctx) {
  const double beta0 = 0.5;
  const std::vector<double> mus{0.05, 0.1, 0.2, 0.5, 1.0, inf};
  PlotData d{{"eps"}, {}};
  for (double mu : mus) d.columns.push_back(fmt::format("k(mu={})", mu));
  for (int i = 0; i <= 99; ++i) {
    const double eps = 0.01 * i;
    std::vector<double> row{eps};
    for (double mu : mus) {
      const auto st = asymptotic_state(Material{eps, mu, beta0, -1.0, 0.4});
      row.push_back(st.zeros.empty() ? nan : st.zeros.front().k);
    }
    d.rows.push_back(row);
  }
  // Independent route: Eq. (18) integrated from R(0) = 0 until R/T settles, against the zero of Eq. (23).
  const std::pair<double, double> points[] = {{0.9, 0.5}, {0.5, inf}, {0.3, 1.0}, {0.7, 0.5}, {0.1, 2.0}};
  std::vector<std::vector<std::string>> rows;
  double worst = 0;
  const auto taus = log_spaced(1e-2, 1e12, 141);
  for (const auto& [eps, mu] : points) {
    const Material m{eps, mu, beta0, -1.0, 0.4};
    const double k = asymptotic_state(m).zeros.front().k;
    CoolingOptions co;
    co.rtol = 1e-10;
    const auto r = cool(m, 1.0, 0.0, taus, co);
    // The last output time before the integrator hands over to the fixed point in closed form.
    std::size_t j = 0;
    for (std::size_t i = 0; i < r.points.size(); ++i)
      if (r.points[i].tau < r.fixed_point_from_tau) j = i;
    const double ratio = r.points[j].R / r.points[j].T;
    const double rel = std::abs(ratio / k - 1.0);
    worst = std::max(worst, rel);
    rows.push_back({fmt::format("{}", eps), fmt::format("{}", mu), fmt::format("{:.8g}", k),
                    fmt::format("{:.8g}", ratio), fmt::format("{:g}", r.points[j].tau), fmt::format("{:.2g}", rel)});
  }
  FigureResult f = theory_figure(6, "asymptotic ratio R/T against eps for several mu (beta0 = 0.5)",
                                 "the zero of Eq. (23) against R/T of Eq. (18) integrated to late times",
                                 "max relative difference over five (eps, mu)",
                                 "for large mu a constant ratio at every eps; for small mu none below a critical eps");
  tolerance_verdict(f, "max |relative difference|", worst, 1e-6,
                    "Eq. (18) settles {:.3g} away from the zero of Eq. (23)");
  Plot p;
  p.title = "Fig. 6: asymptotic ratio R/T (stable zero of Eq. 23) against eps, beta0 = 0.5";
  p.provenance = Provenance::for_command("paper").set("figure", 6).set("beta0", beta0);
  p.data = {d};
  Panel pa{"no line: no stationary ratio (rotational energy survives)", "eps", "R/T"};
  pa.key = "top left";
  for (std::size_t i = 0; i < mus.size(); ++i)
    pa.curves.push_back({0, 1, static_cast<int>(i) + 2, 0, CurveStyle::lines, fmt::format("mu = {}", mus[i]),
                         static_cast<int>(i) + 1});
  p.panels = {pa};
  f.images = draw(p, ctx, "fig06.png");
  f.tables.push_back(table("The zero of Eq. (23) against the late-time R/T of Eq. (18) (from R(0) = 0).",
                           {"eps", "mu", "k of Eq. (23)", "R/T of Eq. (18)", "at tau", "relative difference"}, rows));
  f.details = Json{{"max_relative_difference", worst}};
  return f;
}

FigureResult figure7(const FigureContext& ctx) {
  const double eps = 0.97, beta0 = -0.99;
  const std::vector<double> mus{0.01, 0.05, 0.1, 0.2, 0.5, 1.0, inf};
  const auto taus = log_spaced(1e-2, 1e12, 57);
  PlotData d{{"tau"}, {}};
  for (double tau : taus) d.rows.push_back({tau});
  CoolingOptions co;
  co.rtol = 1e-10;
  const FoldPoint fp = mu1_fold(eps, beta0, 0.4);
  std::vector<std::vector<std::string>> brows;
  bool behaviour = true;
  std::vector<std::vector<CoolingPoint>> coinciding;  // mu = 0.5, 1, inf
  for (double mu : mus) {
    d.columns.push_back(fmt::format("T(mu={})", mu));
    d.columns.push_back(fmt::format("R(mu={})", mu));
    const auto r = cool(Material{eps, mu, beta0, -1.0, 0.4}, 1.0, 0.0, taus, co);
    for (std::size_t i = 0; i < taus.size(); ++i) {
      d.rows[i].push_back(r.points[i].T);
      d.rows[i].push_back(r.points[i].R);
    }
    if (mu >= 0.5) coinciding.push_back(r.points);
    // Late times: R constant below mu1 (over the last two decades), decaying like Haff above it.
    const double late = r.points.back().R / r.points[r.points.size() - 9].R;
    const bool survives = late > 0.5;
    behaviour = behaviour && survives == (mu < fp.mu1);
    brows.push_back({fmt::format("{}", mu), mu < fp.mu1 ? "survives" : "decays", fmt::format("{:.3g}", late),
                     survives ? "survives" : "decays"});
  }
  // The caption's mu1 is mu2(0.97) to five digits; the fold is at 0.1232 (docs/phase.md): the printed mu1 is
  // compared with the computed mu1, and the difference is put down to the paper's label when the printed number is
  // mu2 within the tolerance.
  const PrintedValue& pv = paper_printed(7, "mu1");
  FigureResult f = theory_figure(
      7, "crossover in mu: T and R of Eq. (18) for eps = 0.97, beta0 = -0.99",
      fmt::format("the caption's {} against mu1 and mu2, and R surviving exactly below mu1", pv.text),
      fmt::format("|{} (printed) - mu1 (computed)|, and R surviving exactly below mu1", pv.text),
      fmt::format("R constant for mu < mu1 = {}, decaying above (analytical data)", pv.text));
  std::vector<std::vector<std::string>> rows;
  rows.push_back({pv.where, fmt::format("{}", pv.eps), fmt::format("{}", pv.beta0), pv.text,
                  fmt::format("{:.7f}", fp.mu1), "-", fmt::format("{:.7f}", mu2(eps))});
  const double d1 = std::abs(fp.mu1 - pv.value), d2 = std::abs(mu2(eps) - pv.value);
  printed_verdict(f, d1);
  if (d1 > paper_printed_tolerance && d2 <= paper_printed_tolerance) {
    f.reasons = {"the paper's label"};
    f.why = fmt::format("the printed mu1 = {} is mu2(0.97) = {:.7f} to five digits; the fold of Eq. (23), mu1, is "
                        "{:.7f}, {:.2g} below it",
                        pv.text, mu2(eps), fp.mu1, d1);
  }
  f.notes.push_back(fmt::format("The paper prints mu1 = {} (caption of Fig. 7); that is {} to five digits ({:.7f}); "
                                "the fold of Eq. (23) is at mu1 = {:.7f}, {:.2g} below it (docs/phase.md).",
                                pv.text, d2 < d1 ? "mu2(0.97)" : "mu1", d2 < d1 ? mu2(eps) : fp.mu1, fp.mu1, d1));
  {
    // With beta0 = -0.99 a contact sticks unless it is nearly grazing, so from mu = 0.5 on almost every collision
    // sticks and the curves lie on each other: say by how much they differ.
    double dT = 0, dR = 0;
    for (const auto& pts : coinciding)
      for (std::size_t i = 0; i < pts.size(); ++i) {
        dT = std::max(dT, std::abs(pts[i].T / coinciding.back()[i].T - 1.0));
        if (coinciding.back()[i].R > 0) dR = std::max(dR, std::abs(pts[i].R / coinciding.back()[i].R - 1.0));
      }
    f.notes.push_back(fmt::format("The curves of mu = 0.5, 1 and inf lie on each other: with beta0 = -0.99 a contact "
                                  "sticks unless it is nearly grazing, so from mu = 0.5 on almost every collision "
                                  "sticks as with mu = inf; T and R of mu = 0.5 and 1 differ from those of mu = inf "
                                  "by at most {:.2g} and {:.2g} (relative) over the plotted tau.",
                                  dT, dR));
  }
  if (!behaviour) add_difference(f, "R survives on the wrong side of mu1");
  Plot p;
  p.title = "Fig. 7: Eq. (18) for eps = 0.97, beta0 = -0.99 and several mu";
  p.provenance = Provenance::for_command("paper").set("figure", 7).set("eps", eps).set("beta0", beta0);
  p.data = {d};
  Panel pT{"T", "tau", "T", AxisScale::log, AxisScale::log}, pR{"R", "tau", "R", AxisScale::log, AxisScale::log};
  pT.key = "bottom left";
  pR.key = "bottom left";
  for (std::size_t i = 0; i < mus.size(); ++i) {
    const int c = static_cast<int>(i) + 1;
    pT.curves.push_back({0, 1, 2 * c, 0, CurveStyle::lines, fmt::format("mu = {}", mus[i]), c});
    pR.curves.push_back({0, 1, 2 * c + 1, 0, CurveStyle::lines, fmt::format("mu = {}", mus[i]), c});
  }
  p.panels = {pT, pR};
  f.images = draw(p, ctx, "fig07.png");
  f.tables.push_back(table("The mu1 the paper prints against the computed mu1 and mu2. " + printed_source,
                           printed_header, rows));
  f.tables.push_back(table("R(1e12)/R(1e10): expected and found.", {"mu", "expected", "R(1e12)/R(1e10)", "found"}, brows));
  f.details = Json{{"max_abs_difference", f.value}, {"mu1", fp.mu1}, {"behaviour_as_paper", behaviour}};
  return f;
}

// ---------------------------------------------------------------------------------------------------------------
// Fig. 9: the spins of the Fig. 8 scene at its last snapshot.

std::vector<std::vector<std::string>> kept_snapshots(const fs::path& md) {
  std::vector<std::vector<std::string>> out;
  std::error_code ec;
  if (!fs::is_directory(md, ec)) return out;
  std::vector<fs::path> reps;
  for (const auto& e : fs::directory_iterator(md, ec))
    if (e.is_directory()) reps.push_back(e.path());
  std::sort(reps.begin(), reps.end());
  for (const auto& r : reps) {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(r, ec))
      if (e.path().extension() == ".h5") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    out.push_back(files);
  }
  return out;
}

FigureResult figure9(const FigureContext& ctx) {
  const SimulatedScene s = scene_of(ctx, "fig08");
  auto snaps = kept_snapshots(ctx.dir / "runs" / s.name / "md");
  if (snaps.size() < static_cast<std::size_t>(s.replicas) ||
      std::any_of(snaps.begin(), snaps.end(), [&](const auto& v) { return v.size() != s.snapshot_tau.size(); }))
    snaps = run_scene(s, ctx).md_snapshots;
  // Per replica: the analysis of its last snapshot and the persistence of its top spinners over its snapshots.
  std::vector<double> ln_w, ks_sigma, share, lognormal_ok, persist, chance;
  std::vector<std::vector<std::string>> rows;
  std::size_t count_total = 0;
  double median_all = 0;
  std::vector<double> medians;
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    std::vector<sim::Snapshot> ss;
    for (const auto& f : snaps[k]) ss.push_back(sim::read_snapshot(f));
    const Analysis a = analyze_snapshots(ss, snaps[k], AnalyzeOptions{});
    const SnapshotAnalysis& last = a.snapshots.back();
    if (!last.spin) continue;
    const SpinDistribution& sd = *last.spin;
    const double n = static_cast<double>(sd.n);
    ks_sigma.push_back((std::sqrt(n) * sd.maxwellian_ks - 0.8687) / 0.2603);
    share.push_back(sd.fast_spinner_share);
    lognormal_ok.push_back(sd.lognormal_consistent() ? 1.0 : 0.0);
    count_total += sd.fast_spinner_count;
    medians.push_back(sd.median);
    if (a.persistence.pairs > 0) {
      persist.push_back(a.persistence.mean);
      chance.push_back(a.persistence.chance);
    }
    rows.push_back({std::to_string(k), fmt::format("{:.4g}", sd.median), std::to_string(sd.fast_spinner_count),
                    g4(sd.fast_spinner_share), fmt::format("{:.3g} (critical {:.3g})", sd.maxwellian_ks, sd.maxwellian_ks_critical),
                    fmt::format("{:.3g} (critical {:.3g})", sd.lognormal_ks, sd.lognormal_ks_critical),
                    a.persistence.pairs > 0 ? fmt::format("{:.3g} (chance {:.2g})", a.persistence.mean, a.persistence.chance) : "-"});
    // The pooled histogram: each replica's ln|omega| relative to its own median, so replicas at slightly
    // different temperatures line up.
    const sim::Snapshot& sl = ss.back();
    for (std::size_t i = 0; i < sl.N; ++i) {
      const double w = std::sqrt(sl.w_phys(i, 0) * sl.w_phys(i, 0) + sl.w_phys(i, 1) * sl.w_phys(i, 1) +
                                 sl.w_phys(i, 2) * sl.w_phys(i, 2));
      if (w > 0) ln_w.push_back(std::log(w / sd.median));
    }
  }
  if (ln_w.empty()) throw SolverFailure("fig. 9: no spinning sphere in the Fig. 8 snapshots");
  median_all = 0;  // relative to each replica's median
  const Spread ks = spread(ks_sigma), sh = spread(share), pe = spread(persist), ch = spread(chance);
  // Histogram of ln(|omega|/median) with the Maxwellian of the same median and the fitted log-normal.
  const auto [lo_it, hi_it] = std::minmax_element(ln_w.begin(), ln_w.end());
  const double lo = *lo_it, hi = *hi_it + 1e-9;
  const int bins = 60;
  const double width = (hi - lo) / bins;
  std::vector<double> counts(bins, 0.0);
  double mean = 0, var = 0;
  for (double x : ln_w) {
    counts[std::min(bins - 1, static_cast<int>((x - lo) / width))] += 1;
    mean += x;
  }
  mean /= static_cast<double>(ln_w.size());
  for (double x : ln_w) var += (x - mean) * (x - mean);
  const double sigma = std::sqrt(var / static_cast<double>(ln_w.size()));
  const double total = static_cast<double>(ln_w.size());
  const double unit_median = std::sqrt(2.0 * boost::math::gamma_p_inv(1.5, 0.5));
  const double ms = 3.0 / (unit_median * unit_median);  // Maxwell mean square whose median is 1
  PlotData d{{"ln_w", "count", "maxwell", "lognormal"}, {}};
  for (int b = 0; b < bins; ++b) {
    const double x0 = lo + b * width, x1 = x0 + width;
    const double mx = total * (maxwell_cdf(std::exp(x1), ms) - maxwell_cdf(std::exp(x0), ms));
    const double ln = total * 0.5 * (std::erfc(-(x1 - mean) / (sigma * M_SQRT2)) - std::erfc(-(x0 - mean) / (sigma * M_SQRT2)));
    // An empty bin is 0, below the log axis' floor: as NaN, gnuplot's steps would bridge it at the neighbours' height.
    d.rows.push_back({0.5 * (x0 + x1), counts[b], mx >= 0.01 ? mx : nan, ln >= 0.01 ? ln : nan});
  }
  const double thr = std::log(fast_spinner_factor) + median_all;
  const double ymax = *std::max_element(counts.begin(), counts.end()) * 3;
  PlotData line{{"x", "y"}, {{thr, 0.5}, {thr, ymax}}};
  FigureResult f;
  f.figure = 9;
  f.title = fmt::format("histogram of ln|omega| at tau = {:g}, cellulose acetate (eps = 0.87, mu = 0.25, beta0 = 0.43)",
                        s.tau_max);
  f.compared = "the Maxwellian spins the theory assumes (Eq. 15) against event-driven MD";
  f.quantity = "KS distance of |omega| from the Maxwellian of the same median, in standard deviations of its null law";
  f.statistic = "median over replicas";
  f.value = ks.median;
  f.reference = 0;
  f.sigma = ks.median;
  f.verdict = ks.median > paper_agree_sigma ? verdict_differs : verdict_agrees;
  if (f.verdict == verdict_differs) {
    if (sh.median > paper_tail_share) {
      f.reasons.push_back("tail");
      f.why = fmt::format("tail: fast spinners (|omega| > {} median, {} spheres in all) hold {} of E_rot (median "
                          "over replicas); the top 0.1 % stay the same spheres ({} kept between snapshots, chance {})",
                          fast_spinner_factor, count_total, g4(sh.median), g4(pe.mean), g4(ch.mean));
    } else {
      f.reasons.push_back("unexplained");
      f.why = fmt::format("not Maxwellian, but fast spinners hold only {} of E_rot", g4(sh.median));
    }
  }
  f.paper_says = "strongly non-Gaussian, nearly log-normal, few fast spinners dominate E_rot and keep their identity";
  // The paper's statement holds only as a whole: "nearly log-normal" too, by the KS test of each replica.
  const int lognormal_replicas = static_cast<int>(std::accumulate(lognormal_ok.begin(), lognormal_ok.end(), 0.0));
  const bool lognormal_found = 2 * static_cast<std::size_t>(lognormal_replicas) >= lognormal_ok.size();
  f.as_in_paper = f.verdict == verdict_differs && sh.median > paper_tail_share && pe.n > 0 &&
                  pe.mean > 10 * ch.mean && lognormal_found;
  if (!lognormal_found)
    f.notes.push_back(fmt::format("The paper's \"nearly log-normal\" is not found here: the log-normal is rejected in "
                                  "{} of {} replicas (KS above its 5 % critical value).",
                                  lognormal_ok.size() - static_cast<std::size_t>(lognormal_replicas),
                                  lognormal_ok.size()));
  Plot p;
  p.title = f.title;
  p.provenance = scene_provenance(s).set("figure", 9);
  p.data = {d, line};
  Panel pa{fmt::format("{} spheres pooled; each replica's ln|omega| about its own median", ln_w.size()),
           "ln(|omega| / median)", "spheres per bin", AxisScale::linear, AxisScale::log};
  pa.key = "top right";
  pa.y_min = 0.5;
  pa.y_max = ymax;
  pa.curves = {{0, 1, 2, 0, CurveStyle::steps, "event-driven MD", 1},
               {0, 1, 3, 0, CurveStyle::lines, "Maxwellian of the same median", 2},
               {0, 1, 4, 0, CurveStyle::lines, "fitted log-normal", 3},
               {1, 1, 2, 0, CurveStyle::lines, fmt::format("fast-spinner threshold ({} median)", fast_spinner_factor), 4, 2}};
  p.panels = {pa};
  f.images = draw(p, ctx, "fig09.png");
  f.tables.push_back(table("Per replica, at the last snapshot (roughcool analyze); persistence: the share of the top "
                           "0.1 % spinners of one snapshot that are top spinners of the next.",
                           {"replica", "median |omega|", "fast spinners", "their share of E_rot", "KS from Maxwell",
                            "KS from log-normal", "persistence"},
                           rows));
  f.notes.push_back(fmt::format("Log-normal consistent (KS below its 5 % critical value) in {} of {} replicas.",
                                static_cast<int>(std::accumulate(lognormal_ok.begin(), lognormal_ok.end(), 0.0)),
                                lognormal_ok.size()));
  f.details = Json{{"maxwell_ks_sigma_median", number(ks.median)}, {"maxwell_ks_sigma_spread", number(ks.median_se)},
                   {"fast_spinner_share_median", number(sh.median)}, {"fast_spinner_count", count_total},
                   {"persistence_mean", number(pe.mean)}, {"persistence_se", number(pe.se)},
                   {"persistence_chance", number(ch.mean)}, {"snapshot_tau", s.snapshot_tau},
                   {"lognormal_consistent_replicas", std::accumulate(lognormal_ok.begin(), lognormal_ok.end(), 0.0)}};
  return f;
}

// ---------------------------------------------------------------------------------------------------------------
// Fig. 10: the beta_min family.

FigureResult figure10(const FigureContext& ctx) {
  std::vector<SimulatedScene> family;
  for (const auto& s : paper_scenes(ctx.config.quick, ctx.replicas, ctx.config.seed, ctx.config.density))
    if (s.figure == 10) family.push_back(s);
  std::vector<SceneRun> runs;
  for (const auto& s : family) runs.push_back(run_scene(s, ctx));
  FigureResult f;
  f.figure = 10;
  f.title = "the beta_min family: eps = 0.3, mu = 0.2, beta0 = 0.5";
  f.compared = "Eq. (18) with the floor beta_min against event-driven MD (and DSMC)";
  f.statistic = "worst over the family";
  f.reference = 1;
  Plot p;
  p.title = "Fig. 10: R and T for several beta_min (lines: Eq. 18 with the floor; bars: MD; points: DSMC)";
  std::vector<std::string> floors;
  for (const auto& sc : family) floors.push_back(fmt::format("{}", sc.material.beta_min));
  p.provenance = scene_provenance(family.front())
                     .set("figure", 10)
                     .set("scene", "Fig. 10")
                     .set("beta_min", fmt::format("{}", fmt::join(floors, ", ")));
  p.columns = 2;
  Panel pR{"R (lines: theory; filled circles: MD; open triangles: DSMC)", "tau", "R", AxisScale::log, AxisScale::log},
      pT{"T (lines: theory; filled circles: MD; open triangles: DSMC)", "tau", "T", AxisScale::log, AxisScale::log};
  Panel pq{"R / R theory (bars: MD; open triangles: DSMC)", "tau", "ratio", AxisScale::log, AxisScale::automatic};
  Panel ps{"local slope d ln R / d ln tau (Haff: -2; lines: theory, open circles: MD)", "tau", "slope",
           AxisScale::log, AxisScale::linear};
  pR.key = pT.key = "bottom left";
  pq.key = "bottom right";
  ps.key = "top right";  // the slopes end at -2, where a key at the bottom would cover them
  pq.y_line = 1;
  ps.y_line = -2;
  std::vector<std::vector<std::string>> spatial_rows, end_rows;
  Json checks = Json::array(), spatial = Json::array();
  std::vector<double> R_end;
  std::vector<QuantityCheck> all;
  std::vector<std::string> what;
  std::vector<Why> whys;
  for (std::size_t j = 0; j < runs.size(); ++j) {
    const SceneRun& r = runs[j];
    const FinalDiagnostics d = diagnose(r);
    const bool median_R = d.fast_share.median > paper_median_share;
    const std::vector<QuantityCheck> qs{check_quantity(r, 0, false), check_quantity(r, 1, median_R)};
    const RateCheck rate = rate_check(r);
    explain(whys, qs, d, rate, fmt::format("beta_min = {}", r.scene.material.beta_min));
    for (const auto& q : qs) {
      all.push_back(q);
      what.push_back(fmt::format("{}/theory, beta_min = {}", q.name, r.scene.material.beta_min));
      Json c = check_details(q);
      c["beta_min"] = r.scene.material.beta_min;
      checks.push_back(c);
    }
    std::vector<double> Rm, Rms, Tm, Tms, Rd, Rds, Td, Tds;
    central(r.md, r.tau.size(), 1, median_R, Rm, Rms);
    central(r.md, r.tau.size(), 0, false, Tm, Tms);
    central(r.ds, r.tau.size(), 1, median_R, Rd, Rds);
    central(r.ds, r.tau.size(), 0, false, Td, Tds);
    R_end.push_back(Rm.back());
    const auto sR = local_slope(r.tau, r.R_th), mR = local_slope(r.tau, Rm);
    PlotData dd{{"tau", "R_th", "R_md", "R_md_se", "T_th", "T_md", "T_md_se", "ratio", "slope_th", "slope_md",
                 "R_ds", "T_ds", "ratio_ds", "ratio_se"},
                {}};
    for (std::size_t i = 0; i < r.tau.size(); ++i)
      if (r.tau[i] > 0)
        dd.rows.push_back({r.tau[i], r.R_th[i], Rm[i], Rms[i], r.T_th[i], Tm[i], Tms[i], Rm[i] / r.R_th[i], sR[i],
                           mR[i], Rd[i], Td[i], Rd[i] / r.R_th[i], Rms[i] / r.R_th[i]});
    p.data.push_back(dd);
    const int c = static_cast<int>(j) + 1;
    const std::string lab = fmt::format("beta_min = {}", r.scene.material.beta_min);
    // Markers first, the theory's lines last (drawn on top, so the markers do not hide them); DSMC open
    // triangles (dash 2), MD filled circles with bars.
    pR.curves.insert(pR.curves.begin() + static_cast<std::ptrdiff_t>(2 * j),
                     {{j, 1, 3, 4, CurveStyle::error_bars, "", c}, {j, 1, 11, 0, CurveStyle::points, "", c, 2}});
    pR.curves.push_back({j, 1, 2, 0, CurveStyle::lines, lab, c, 1, 1.5});
    pT.curves.insert(pT.curves.begin() + static_cast<std::ptrdiff_t>(2 * j),
                     {{j, 1, 6, 7, CurveStyle::error_bars, "", c}, {j, 1, 12, 0, CurveStyle::points, "", c, 2}});
    pT.curves.push_back({j, 1, 5, 0, CurveStyle::lines, lab, c, 1, 1.5});
    pq.curves.push_back({j, 1, 8, 14, CurveStyle::error_bars, lab, c});
    pq.curves.push_back({j, 1, 13, 0, CurveStyle::points, "", c, 2});
    ps.curves.push_back({j, 1, 9, 0, CurveStyle::lines, lab + " theory", c});
    ps.curves.push_back({j, 1, 10, 0, CurveStyle::points, "", c});
    spatial_rows.push_back(spatial_row(r.scene.label, d));
    Json sp = spatial_details(d);
    sp["beta_min"] = r.scene.material.beta_min;
    sp["collision_rate_over_enskog"] = rate_details(rate);
    spatial.push_back(sp);
    end_rows.push_back({fmt::format("{}", r.scene.material.beta_min), fmt::format("{:g}", r.scene.tc),
                        std::to_string(r.md.size()), std::to_string(r.collapsed), std::to_string(r.tc_elastic),
                        g4(r.R_th.back()), qs[1].md.text(), qs[1].ds.text(), qs[0].md.text(), qs[0].ds.text(),
                        fmt::format("{:.4f} ± {:.4f}", rate.ratio, rate.ratio_se), fmt::format("{:.1f}", r.seconds)});
  }
  set_why(f, whys);
  const std::string worst = judge(f, all, what);
  f.quantity = f.verdict == verdict_agrees
                   ? fmt::format("T/T_theory and R/T_theory at tau = {:g}", family.front().tau_max)
                   : fmt::format("{} at tau = {:g} (the worst of the family)", worst, family.front().tau_max);
  // The paper: the plateau of R lasts longer the closer beta_min is to -1, i.e. late R falls with beta_min.
  bool ordered = true;
  for (std::size_t j = 1; j < R_end.size(); ++j) ordered = ordered && R_end[j] <= R_end[j - 1];
  f.paper_says = "simulations only: a plateau of R, then Haff decay, the later the closer beta_min is to -1";
  f.as_in_paper = ordered;
  p.panels = {pR, pT, pq, ps};
  f.images = draw(p, ctx, "fig10.png");
  f.notes.push_back(tc_rule_text());
  f.notes.push_back(fmt::format("Late R ordered as the paper says (falling as beta_min rises): {}.", ordered ? "yes" : "no"));
  f.tables.push_back(table(fmt::format("At tau = {:g}: ratios to the theory, mean ± standard error over replicas (R: "
                                       "the geometric median ×/÷ the factor of its spread, from ln R, where fast "
                                       "spinners hold more than {} of E_rot), as the verdict.",
                                       family.front().tau_max, paper_median_share),
                           {"beta_min", "t_c", "replicas", "collapsed", "t_c-elastic collisions", "R theory",
                            "R MD/theory", "R DSMC/theory", "T MD/theory", "T DSMC/theory",
                            "collision rate over Enskog's, MD/DSMC", "seconds"},
                           end_rows));
  f.tables.push_back(table("Spatial diagnostics of the final MD snapshots (roughcool analyze, grid 4).", spatial_header,
                           spatial_rows));
  f.details = Json{{"checks", checks}, {"spatial", spatial}, {"late_R_ordered_as_paper", ordered},
                   {"tc_rule", tc_rule_text()}};
  return f;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

FinalDiagnostics diagnose_snapshots(const std::vector<std::string>& files) {
  FinalDiagnostics d;
  std::vector<double> flow, share, S, lt;
  for (const auto& file : files) {
    const auto a = analyze_snapshot(sim::read_snapshot(file), AnalyzeOptions{}, file);
    if (a.spatial) {
      flow.push_back(a.spatial->flow_energy_fraction);
      S.push_back(a.spatial->S_kmin);
      lt.push_back(a.spatial->local_temperature_ratio);
      if (a.spatial->homogeneous) ++d.homogeneous;
      for (const auto& w : a.spatial->inhomogeneous_by)
        if (std::find(d.inhomogeneous_by.begin(), d.inhomogeneous_by.end(), w) == d.inhomogeneous_by.end())
          d.inhomogeneous_by.push_back(w);
    }
    share.push_back(a.spin ? a.spin->fast_spinner_share : 0.0);
    if (a.spin) {
      ++d.spin_replicas;
      if (a.spin->lognormal_consistent()) ++d.lognormal_consistent;
    }
    d.md.push_back(a);
  }
  d.flow = spread(flow);
  d.fast_share = spread(share);
  d.S_kmin = spread(S);
  d.local_T = spread(lt);
  return d;
}

Spread spread(std::vector<double> x) {
  Spread s;
  std::erase_if(x, [](double v) { return !std::isfinite(v); });
  s.n = x.size();
  if (s.n == 0) {
    s.mean = s.se = s.median = s.median_se = nan;
    return s;
  }
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  double var = 0;
  for (double v : x) var += (v - s.mean) * (v - s.mean);
  s.se = s.n > 1 ? std::sqrt(var / static_cast<double>(s.n - 1) / static_cast<double>(s.n)) : nan;
  std::sort(x.begin(), x.end());
  const auto med = [](const std::vector<double>& v) {
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  s.median = med(x);
  std::vector<double> dev;
  for (double v : x) dev.push_back(std::abs(v - s.median));
  std::sort(dev.begin(), dev.end());
  s.median_se = s.n > 1 ? 1.2533 * 1.4826 * med(dev) / std::sqrt(static_cast<double>(s.n)) : nan;
  return s;
}

double sigmas(double x, double ref, double se) {
  const double d = std::abs(x - ref);
  if (d == 0) return 0;
  if (!(se > 0)) return inf;
  return d / se;
}

std::span<const PrintedValue> paper_printed_values() { return printed_values; }

const PrintedValue* find_paper_printed(int figure, std::string_view quantity) {
  for (const auto& p : printed_values)
    if (p.figure == figure && quantity == p.quantity) return &p;
  return nullptr;
}

const PrintedValue& paper_printed(int figure, std::string_view quantity) {
  if (const PrintedValue* p = find_paper_printed(figure, quantity)) return *p;
  throw SolverFailure(fmt::format("docs/paper-printed-values.csv has no {} of Fig. {}", quantity, figure));
}

Estimate estimate(std::vector<double> x, bool log) {
  Estimate e;
  e.log = log;
  if (log)
    for (double& v : x) v = v > 0 ? std::log(v) : nan;
  const Spread s = spread(std::move(x));
  e.n = s.n;
  e.value = log ? std::exp(s.median) : s.mean;
  e.spread = log ? std::exp(s.median_se) : s.se;
  return e;
}

std::string Estimate::text() const {
  if (log) return fmt::format("{} ×/÷ {}", g4(value), std::isfinite(spread) ? fmt::format("{:.3g}", spread) : "-");
  return fmt::format("{} ± {}", g4(value), std::isfinite(spread) ? fmt::format("{:.2g}", spread) : "-");
}

std::string Estimate::statistic() const {
  return log ? "geometric median ×/÷ factor (median and spread of ln over replicas)"
             : "mean ± standard error over replicas";
}

double Estimate::sigmas_from(double ref) const {
  return log ? sigmas(std::log(value), std::log(ref), std::log(spread)) : sigmas(value, ref, spread);
}

double Estimate::standard_error() const { return log ? std::log(spread) : spread; }

double welch_dof(const Estimate& a, const Estimate& b) {
  const double va = std::pow(a.standard_error(), 2), vb = std::pow(b.standard_error(), 2);
  if (!(a.dof() > 0) || !(b.dof() > 0) || !std::isfinite(va) || !std::isfinite(vb)) return 0;
  if (va + vb == 0) return a.dof() + b.dof();
  return (va + vb) * (va + vb) / (va * va / a.dof() + vb * vb / b.dof());
}

double md_vs_dsmc_dof(const Estimate& md, const Estimate& ds) {
  return std::min({welch_dof(md, ds), md.dof(), ds.dof()});
}

double enskog_rate_ratio(const std::vector<sim::Row>& rows) {
  if (rows.size() < 2) return nan;
  double integral = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const sim::Row &a = rows[i - 1], &b = rows[i];
    if (!(b.tau > a.tau) || !(a.T >= 0) || !(b.T >= 0)) return nan;
    integral += a.tau > 0 ? 0.5 * (std::sqrt(a.T) * a.tau + std::sqrt(b.T) * b.tau) * std::log(b.tau / a.tau)
                          : 0.5 * (std::sqrt(a.T) + std::sqrt(b.T)) * (b.tau - a.tau);
  }
  integral *= 0.75;
  return integral > 0 ? (rows.back().collisions_per_particle - rows.front().collisions_per_particle) / integral : nan;
}

double Estimate::sigmas_from(const Estimate& o) const {
  if (log != o.log) throw SolverFailure("paper: an estimate of ln compared with one of the mean");
  return log ? sigmas(std::log(value), std::log(o.value), std::hypot(std::log(spread), std::log(o.spread)))
             : sigmas(value, o.value, std::hypot(spread, o.spread));
}

std::vector<SimulatedScene> paper_scenes(bool quick, int replicas, std::uint64_t seed, sim::PaperDensity density) {
  const double phi = paper_packing_fraction(density);
  std::vector<SimulatedScene> out;
  const auto add = [&](int fig, const std::string& name, const std::string& label, Material m, double tau_max,
                       std::vector<double> snaps, double tc) {
    SimulatedScene s;
    s.figure = fig;
    s.name = name;
    s.label = label;
    s.material = m;
    s.phi = phi;
    s.tau_max = tau_max;
    s.snapshot_tau = std::move(snaps);
    s.tc = tc;
    s.replicas = replicas;
    s.seed = seed;
    s.dsmc_N = paper_dsmc_N(quick);
    s.dsmc_replicas = paper_dsmc_replicas(quick, replicas);
    out.push_back(s);
  };
  const double t23 = quick ? 1e4 : 1e5, t8 = quick ? 1e5 : 1e6, t10 = quick ? 1e6 : 1e7;
  add(2, "fig02", "Fig. 2 (eps = 0.9, mu = 0.5, beta0 = 0.5)", scene_material(Scene::fig2), t23, {t23}, 0);
  add(3, "fig03", "Fig. 3 (eps = 0.3, mu = 0.2, beta0 = 0.5)", scene_material(Scene::fig3), t23, {t23}, 0);
  add(8, "fig08", "Fig. 8 (eps = 0.87, mu = 0.25, beta0 = 0.43)", scene_material(Scene::fig8), t8,
      {t8 / 10, t8 / std::sqrt(10.0), t8}, 0);
  for (double bmin : fig10_beta_min) {
    Material m = scene_material(Scene::fig10);
    m.beta_min = bmin;
    add(10, fmt::format("fig10_bmin{}", bmin), fmt::format("Fig. 10, beta_min = {}", bmin), m, t10, {t10},
        fig10_tc);
  }
  return out;
}

void validate(const SimulatedScene& s) {
  const sim::Params p = md_params(s);
  sim::validate(p);
  sim::validate(md_options(s, "x"));
  sim::validate(ds_params(s));
  sim::validate_replicas(s.replicas, 0);
  sim::validate_replicas(s.dsmc_replicas, 0);
}

std::string tc_rule_text() { return fig10_tc_rule; }

FigureResult compute_figure(int k, const FigureContext& ctx) {
  switch (k) {
    case 1: return figure1(ctx);
    case 2:
      return simulated_figure(2, ctx, "cooling in the rough phase (eps = 0.9, mu = 0.5, beta0 = 0.5)",
                              "good agreement of theory and simulation over the whole cooling range", true);
    case 3:
      return simulated_figure(3, ctx, "cooling in the smooth phase (eps = 0.3, mu = 0.2, beta0 = 0.5)",
                              "theory and simulation agree; R survives, T decays like Haff's law", true);
    case 4: return figure4(ctx);
    case 5: return figure5(ctx);
    case 6: return figure6(ctx);
    case 7: return figure7(ctx);
    case 8: {
      FigureResult f = simulated_figure(8, ctx, "cellulose acetate, intermediate phase (eps = 0.87, mu = 0.25, beta0 = 0.43)",
                                        "theory predicts a constant R/T, simulations show a persistent R: they differ", false);
      // The caption places the material between mu1 and mu2: the printed values beside the computed ones.
      std::vector<std::vector<std::string>> rows;
      const double worst = printed_check(8, rows);
      f.tables.push_back(table(fmt::format("The transition values the paper prints against the computed ones (max "
                                           "|difference| {:.2g}; mu = 0.25 lies between them). {}",
                                           worst, printed_source),
                               printed_header, rows));
      f.details["printed_max_abs_difference"] = worst;
      return f;
    }
    case 9: return figure9(ctx);
    case 10: return figure10(ctx);
  }
  throw InvalidParameter("figure", "an integer in [1, 10]", k);
}

}  // namespace roughcool::compare::detail
