#include "plot_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::app {

void PlotOptions::add_to(CLI::App& cmd, const std::string& what) {
  cmd.add_option("--plot", file,
                 "also draw " + what + " into FILE.png with gnuplot (its script, with the plotted data, goes to "
                 "FILE.gp beside it)")
      ->type_name("FILE.png");
}

void PlotOptions::check() const {
  if (wanted()) compare::check_plot_target(file, "--plot");
}

void PlotOptions::draw(const compare::Plot& plot) const {
  if (wanted()) compare::write_plot(plot, file);
}

compare::PlotData plot_data(const Table& t) { return {t.columns, t.rows}; }

void add_column_curves(compare::Panel& panel, const Table& t, std::size_t data) {
  for (std::size_t i = 1; i < t.columns.size(); ++i)
    panel.curves.push_back({data, 1, static_cast<int>(i + 1), 0, compare::CurveStyle::lines, t.columns[i],
                            static_cast<int>(i)});
}

namespace {

std::size_t column(const Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return i;
  throw SolverFailure(fmt::format("plot: the time series has no column '{}'", name));
}

}  // namespace

compare::Plot series_plot(const Table& series, const Provenance& meta, const Material& m, bool theory,
                          const std::string& what) {
  using namespace compare;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t c_tau = column(series, "tau"), c_T = column(series, "T"), c_R = column(series, "R");
  const bool se = series.columns.size() > 4;
  const std::size_t c_Tse = se ? column(series, "T_se") : 0, c_Rse = se ? column(series, "R_se") : 0;

  std::vector<double> taus;
  for (const auto& row : series.rows) taus.push_back(row[c_tau]);
  std::vector<CoolingPoint> th;
  std::string theory_note = theory ? "" : " (no theory: Eq. (18) has no cohesion or t_c)";
  if (theory && !series.rows.empty()) {
    try {
      CoolingOptions o;
      o.rtol = 1e-10;
      th = cool(m, series.rows[0][c_T], series.rows[0][c_R], taus, o).points;
    } catch (const InvalidParameter& e) {
      theory_note = fmt::format(" (no theory: {})", e.what());
    }
  }
  PlotData d{{"tau", "T", "T_se", "R", "R_se", "R_over_T", "T_theory", "R_theory", "R_over_T_theory",
              "T_over_theory", "R_over_theory", "T_over_theory_se", "R_over_theory_se"},
             {}};
  for (std::size_t i = 0; i < series.rows.size(); ++i) {
    const auto& r = series.rows[i];
    const double T = r[c_T], R = r[c_R];
    const double Tt = th.empty() ? nan : th[i].T, Rt = th.empty() ? nan : th[i].R;
    const double Tse = se ? r[c_Tse] : nan, Rse = se ? r[c_Rse] : nan;
    d.rows.push_back({r[c_tau], T, Tse, R, Rse, R / T, Tt, Rt, Rt / Tt, T / Tt, R / Rt, Tse / Tt, Rse / Rt});
  }
  const CurveStyle sim_style = se ? CurveStyle::error_bars : CurveStyle::points;
  const auto sim_curve = [&](int y, int err, const std::string& title, int colour) {
    Curve c{0, 1, y, se ? err : 0, se && err > 0 ? sim_style : CurveStyle::points, title, colour};
    return c;
  };
  const bool with_theory = !th.empty();
  Plot p;
  p.title = fmt::format("{}: eps = {}, mu = {}, beta0 = {}{}", what, m.eps, m.mu, m.beta0, theory_note);
  p.provenance = meta;
  p.data = {d};
  p.columns = 2;
  Panel energies{"temperatures", "tau", "T, R", AxisScale::automatic, AxisScale::automatic};
  energies.key = "bottom left";
  energies.curves = {sim_curve(2, 3, "T " + what, 1), sim_curve(4, 5, "R " + what, 2)};
  Panel ratio{"R/T", "tau", "R/T", AxisScale::automatic, AxisScale::automatic};
  ratio.key = "bottom right";
  ratio.curves = {sim_curve(6, 0, "R/T " + what, 3)};
  if (with_theory) {
    energies.curves.push_back({0, 1, 7, 0, CurveStyle::lines, "T, Eq. (18)", 1});
    energies.curves.push_back({0, 1, 8, 0, CurveStyle::lines, "R, Eq. (18)", 2});
    ratio.curves.push_back({0, 1, 9, 0, CurveStyle::lines, "R/T, Eq. (18)", 3});
  }
  p.panels = {energies, ratio};
  if (with_theory) {
    Panel versus{what + " / theory", "tau", "simulation / Eq. (18)", AxisScale::automatic, AxisScale::linear};
    versus.key = "bottom left";
    versus.y_line = 1.0;
    // With replicas the ratios carry the standard error over them (of the numerator; the theory has none).
    versus.curves = {sim_curve(10, 12, "T / T theory", 1), sim_curve(11, 13, "R / R theory", 2)};
    p.panels.push_back(versus);
  }
  return p;
}

}  // namespace roughcool::app
