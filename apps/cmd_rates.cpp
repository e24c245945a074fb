// roughcool rates: dT/dtau and dR/dtau of the homogeneous cooling state, Eq. (18), at one state (T, R), by the
// closed form, by quadrature of the collision integral, or by Monte Carlo with the raw collision rule.
#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "output.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_montecarlo.hpp"
#include "roughcool/theory/hcs_quadrature.hpp"
#include "roughcool/theory/hcs_rates.hpp"

namespace roughcool::app {
namespace {


struct RatesArgs : CommandArgs {
  MaterialOptions material;
  OutputOptions output;
  double T = 1.0, R = 0.0;
  RateMethod method = RateMethod::closed;
  std::uint64_t samples = 1'000'000;
  std::uint64_t seed = 1;
  double kappa = 0.0;
};

struct RatesResult {
  Provenance meta;
  double alpha = 0, dT = 0, dR = 0, dlnT = 0, aT = 0, aR = 0;
  nlohmann::ordered_json std_error;  ///< montecarlo only
};

RatesResult run_rates(const RatesArgs& a) {
  const Material m = a.material.get();
  const RateMethod method = a.method;
  // The state's range is the library's (validate_state) for the closed form and Monte Carlo, which scale by
  // T^{3/2} R/T; the quadrature is called with alpha = R/(qT) alone, so it answers up to R = 1e300.
  if (method == RateMethod::quadrature) {
    validate_state(a.T, 0.0);
    if (!(a.R >= 0.0 && a.R <= 1e300))
      throw InvalidParameter("R", "[0, 1e300] (quadrature: R enters only through R/(qT))", a.R);
  }
  validate(Cohesion{a.kappa});
  if (a.kappa > 0.0 && method != RateMethod::montecarlo)
    throw InvalidParameter("kappa", "0 unless --method montecarlo (cohesion has no closed form)", a.kappa);

  const double alpha = a.R / (m.q * a.T);
  const double sqrtT = std::sqrt(a.T);
  Provenance meta = Provenance::for_command("rates");
  meta.material(m).set("T", a.T).set("R", a.R).set("alpha", json_number(alpha));
  meta.set("model", "homogeneous cooling state, Eq. (18) (Gaussian velocities and spins)");
  meta.set("units", "T = T_tr/T_tr(0), R = T_rot/T_tr(0), tau = nu sqrt(T_tr(0)) t");
  meta.set("method", std::string(enum_name(a.method)));

  double dT = 0, dR = 0, dlnT = 0, aT = 0, aR = 0;
  nlohmann::ordered_json std_error;
  switch (method) {
    case RateMethod::closed: {
      const HcsRates r = hcs_rates(m, a.T, a.R);
      dT = r.dT_dtau;
      dR = r.dR_dtau;
      dlnT = r.dlnT_dtau;
      aT = r.reduced.trans;
      aR = r.reduced.rot;
      meta.set("tolerance", "rounding: <= 1e-13 relative to the largest term of each rate (tests: <= 1e-15)");
      break;
    }
    case RateMethod::quadrature: {
      const QuadratureOptions qo;
      const QuadratureRates r = hcs_reduced_rates_quadrature(m, alpha, qo);
      aT = r.reduced.trans;
      aR = r.reduced.rot;
      dT = a.T * sqrtT * aT;
      dR = a.T * sqrtT * aR;
      dlnT = sqrtT * aT;
      meta.set("tolerance", qo.rel_tol).set("error_estimate", r.rel_error).set("intervals", r.intervals);
      meta.set("quadrature", "GSL QAG, 61-point Gauss-Kronrod, in the impact angle (paper Appendix)");
      break;
    }
    case RateMethod::montecarlo: {
      MonteCarloOptions mo;
      mo.samples = a.samples;
      mo.seed = a.seed;
      mo.cohesion.kappa = a.kappa;
      const double pairs = static_cast<double>(a.samples);
      announce_long_work("rates", fmt::format("{:.3g} Monte Carlo pairs at about {:.0g} per second on one core", pairs,
                                              montecarlo_pairs_per_second),
                         pairs / montecarlo_pairs_per_second);
      const MonteCarloRates r = hcs_rates_montecarlo(m, a.T, a.R, mo);
      dT = r.dT_dtau;
      dR = r.dR_dtau;
      aT = r.reduced.trans;
      aR = r.reduced.rot;
      dlnT = sqrtT * aT;
      meta.set("samples", a.samples).set("seed", a.seed).set("stream", 0).set("kappa", a.kappa);
      meta.set("normal", "fixed e_z").set("sampling", "pair frame (v12, w12)");
      std_error["dT_dtau"] = json_number(r.se_dT);
      std_error["dR_dtau"] = json_number(r.se_dR);
      std_error["a_T"] = json_number(r.reduced_se.trans);
      std_error["a_R"] = json_number(r.reduced_se.rot);
      break;
    }
  }
  if (!std::isfinite(aT) || !std::isfinite(aR))
    throw SolverFailure(fmt::format("rates: non-finite result a_T = {}, a_R = {}", aT, aR));
  return {meta, alpha, dT, dR, dlnT, aT, aR, std_error};
}

void write_rates(const RatesResult& r, const RatesArgs& a) {
  const auto& [meta, alpha, dT, dR, dlnT, aT, aR, std_error] = r;
  if (a.output.json) {
    nlohmann::ordered_json j;
    j["dT_dtau"] = json_number(dT);
    j["dR_dtau"] = json_number(dR);
    j["dlnT_dtau"] = json_number(dlnT);
    j["reduced"] = {{"a_T", json_number(aT)}, {"a_R", json_number(aR)}};
    if (!std_error.empty()) j["std_error"] = std_error;
    write_output(a.output.out_file, json_text(meta, j));
    return;
  }
  Table t;
  t.columns = {"T", "R", "alpha", "dT_dtau", "dR_dtau", "dlnT_dtau", "a_T", "a_R"};
  t.rows.push_back({a.T, a.R, alpha, dT, dR, dlnT, aT, aR});
  if (!std_error.empty()) {
    t.columns.insert(t.columns.end(), {"se_dT_dtau", "se_dR_dtau"});
    t.rows.back().insert(t.rows.back().end(), {std_error.at("dT_dtau").get<double>(), std_error.at("dR_dtau").get<double>()});
  }
  write_table(meta, t, false, a.output.out_file);
}

void add_rates_options(CLI::App& cmd, RatesArgs& a) {
  CLI::App* c = &cmd;
  RatesArgs* args = &a;
  args->material.add_to(*c);
  c->add_option("--T", args->T, "translational temperature T = T_tr/T_tr(0), in [1e-200, 1e200]")->capture_default_str();
  c->add_option("--R", args->R, "rotational temperature R = T_rot/T_tr(0), in [0, 1e200] (quadrature: [0, 1e300], as it takes R only through R/(qT))")->capture_default_str();
  add_enum_option(*c, "--method", args->method,
                  "closed (Eq. 18, stable rearrangement), quadrature (adaptive, impact-angle integral), montecarlo "
                  "(sampled pairs, with standard errors)");
  c->add_option("--samples", args->samples,
                fmt::format("montecarlo: number of sampled colliding pairs, at most {:g} (1e7 take about 2 s on one core)",
                            static_cast<double>(max_montecarlo_samples)))
      ->transform(count_in_range("samples", 2, static_cast<double>(max_montecarlo_samples)))
      ->capture_default_str();
  c->add_option("--seed", args->seed, "montecarlo: random seed (Philox stream (seed, 0)); recorded in the output")
      ->transform(seed_value())
      ->capture_default_str();
  c->add_option("--kappa", args->kappa,
                "montecarlo only: cohesion strength of Eq. (31), kappa = 2 F0 Dt1/m in units of (velocity)^(6/5) "
                "at T_tr(0) = 1; 0 = pure Coulomb friction")
      ->capture_default_str();
  args->output.add_to(*c);
}

const RegisterCommand reg = command<RatesArgs, RatesResult>(
    "rates",
    "Cooling rates of the homogeneous cooling state at one state (T, R): dT/dtau = T^{3/2} a_T(alpha) and "
    "dR/dtau = T^{3/2} a_R(alpha), alpha = R/(q T), Eq. (18) extended by the beta_min floor. T = T_tr/T_tr(0), "
    "R = T_rot/T_tr(0), tau = nu sqrt(T_tr(0)) t. Three independent methods: the closed form, quadrature of the "
    "collision integral over Maxwellians, and Monte Carlo with the raw collision rule.",
    add_rates_options, run_rates, write_rates);

}  // namespace
}  // namespace roughcool::app
