// roughcool sonine: the first Sonine approximation of the homogeneous cooling state for the Walton rule: the
// stationary theta = R/T and cumulants a20, a02, a11, or (with a time grid) T, R and the cumulants against tau
// (docs/sonine.md).
#include <fmt/format.h>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/sonine.hpp"

namespace roughcool::app {
namespace {

struct SonineArgs : CommandArgs {
  MaterialOptions material;
  SonineOptions sonine;
  TimeGridOptions grid;
  double r0 = 1.0;
  OutputOptions output;
  bool trajectory() const {
    return was_given("--tau-max") || was_given("--tau-min") || was_given("--points") || was_given("--R0");
  }
};

struct SonineResult {
  bool trajectory = false;
  SonineStationary stationary;
  TableResult table;
  Provenance meta;
};

void add_sonine_options(CLI::App& c, SonineArgs& a) {
  a.material.add_to(c);
  c.get_option("--q")->description("reduced moment of inertia q = 4I/(m a^2), in [1e-3, 2/3] (below 1e-3 the "
                                   "quadrature of the moments does not reach its tolerance); 0.4 = homogeneous spheres");
  c.add_option("--rel-tol", a.sonine.rel_tol,
               "relative tolerance of the impact-angle quadrature of the collisional moments, in [1e-14, 1e-2]")
      ->capture_default_str();
  a.grid.add_to(c);
  c.get_option("--tau-max")->description("last output time of the log-spaced grid, > tau-min, at most 1e12");
  c.add_option("--R0", a.r0, "trajectories: R(0)/T(0), in (0, 1e6] (the trajectory is integrated in ln R, so it "
                             "cannot start from R = 0 as roughcool cool can: take a small R0); default 1 = "
                             "equipartition; the cumulants start at 0")
      ->capture_default_str();
  a.output.add_to(c);
  c.footer("Without a time option: the stationary state. With --tau-min, --tau-max, --points or --R0: the "
           "trajectory from T(0) = 1, R(0) = R0 with Gaussian statistics, as CSV tau, T, R, a20, a02, a11.");
}

SonineResult run_sonine(const SonineArgs& a) {
  SonineResult r;
  const Material m = a.material.get();
  validate(a.sonine);
  r.trajectory = a.trajectory();
  if (r.trajectory) {
    SonineStart s;
    s.r0 = a.r0;
    const std::vector<double> taus = a.grid.grid();
    const SonineTrajectory tr = [&] {
      try {
        return sonine_trajectory(m, s, taus, a.sonine);
      } catch (const InvalidParameter& e) {
        // The output times are the grid's: a time out of range is --tau-max's.
        if (e.name() == "tau" && taus.back() > 1e12) throw InvalidParameter("tau_max", "(tau_min, 1e12]", a.grid.tau_max);
        throw;
      }
    }();
    r.table.table.columns = {"tau", "T", "R", "a20", "a02", "a11"};
    for (const auto& p : tr.points) r.table.table.rows.push_back({p.tau, p.T, p.R, p.a.a20, p.a.a02, p.a.a11});
    r.table.meta = sonine_provenance(m, a.sonine, s, tr);
    return r;
  }
  r.stationary = sonine_stationary(m, a.sonine);
  r.meta = sonine_provenance(m, a.sonine, r.stationary);
  return r;
}

void write_sonine(const SonineResult& r, const SonineArgs& a) {
  if (r.trajectory) {
    write_table_result(r.table, a);
    return;
  }
  const SonineStationary& s = r.stationary;
  if (a.output.json) {
    const std::string text = json_text(r.meta, sonine_json(s));
    write_output(a.output.out_file, text);
    return;
  }
  std::string text = r.meta.lines("# ");
  auto num = [](const std::optional<double>& x) { return x ? fmt::format("{:.8g}", *x) : std::string("undefined"); };
  text += fmt::format("theta: {}\na20: {}\na02: {}\na11: {}\n", num(s.theta), num(s.a20), num(s.a02), num(s.a11));
  if (!s.reason.empty()) text += fmt::format("reason: {}\n", s.reason);
  text += fmt::format("closure: {}\n", s.closure_breaks ? "breaks: " + s.closure_reason : std::string("holds"));
  if (s.gaussian_theta) text += fmt::format("gaussian theta: {:.8g}\n", *s.gaussian_theta);
  if (s.unstable_theta) text += fmt::format("unstable theta: {:.8g}\n", *s.unstable_theta);
  if (s.cooling_rate) text += fmt::format("cooling rate -dlnT/ds: {:.8g}\n", *s.cooling_rate);
  write_output(a.output.out_file, text);
}

const RegisterCommand reg = command<SonineArgs, SonineResult>(
    "sonine",
    "First Sonine approximation of the homogeneous cooling state for Coulomb friction: the stationary "
    "theta = T_rot/T_tr and the fourth cumulants a20, a02, a11 (null, with the reason, where no stationary state "
    "exists or there is no spin; says where the closure breaks), or with a time grid the trajectory of T, R and the "
    "cumulants.",
    add_sonine_options, run_sonine, write_sonine);

}  // namespace
}  // namespace roughcool::app
