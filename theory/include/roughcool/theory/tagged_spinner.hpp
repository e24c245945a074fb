#pragma once
// One tagged sphere with spin omega in a Gaussian homogeneous-cooling bath (T, R), collided by the Walton rule
// (collision.hpp), and what follows from it: whether a fast spinner detaches from the bulk (escape), the spin it
// keeps, the rotational energy the escaped population keeps and the time at which it overtakes the bulk's.
// Derivation: docs/tail.md.
//
// Units as in hcs_rates.hpp (mass 1, diameter 1, tau = nu sqrt(T_tr(0)) t); a sphere collides (3/4) sqrt(T) times
// per unit tau, so a collision average <X> becomes the rate (3 sqrt(pi)/4) E[max(0, -g_n) X] over the partner's and
// the tagged sphere's velocities (Maxwellians at T) and the partner's spin (Maxwellian at R).
#include <optional>
#include <string>
#include <vector>

#include "roughcool/theory/material.hpp"
#include "roughcool/theory/phase_boundary.hpp"
#include "roughcool/theory/provenance.hpp"

namespace roughcool {

/// Rates of the spin omega (magnitude s) of a tagged sphere: isotropy makes the mean change parallel to omega.
struct SpinRates {
  double drift = 0;   ///< d<omega . omega_hat>/dtau: the mean spin change along the spin (negative: spin is lost)
  double spread = 0;  ///< d<|Delta omega|^2>/dtau: the mean squared spin change per unit time
  double energy = 0;  ///< d<|omega|^2>/dtau = 2 s drift + spread
};

/// Collision integrals of the Walton rule over the impact geometry and the relative velocity, by quadrature.
/// T in (0, 1e200], R in [0, 1e200], spin in [0, 1e150]. Throws InvalidParameter.
SpinRates tagged_spin_rates(const Material& m, double T, double R, double spin);

/// What a spin far above the bath's does per unit tau at T = 1, bath ratio k = R/T (reduced-time form, docs/tail.md):
/// drift -> -(offset + slope s), spread -> spread_slope s^2 + O(1) for s -> inf.
struct LargeSpinLimit {
  double offset = 0;        ///< 3 pi^{3/2} mu (1+eps) / (16 q) without a floor, finite mu; 0 with mu = inf or a floor
  double slope = 0;         ///< eta_x / (2q), eta_x = eta0 (mu = inf), eta_min (floor), 0 otherwise
  double spread_slope = 0;  ///< eta_x^2 / (2 q^2)
};
LargeSpinLimit large_spin_limit(const Material& m);

struct TailOptions {
  std::vector<double> sizes{1e4, 1e5, 1e6, 1e7, 1e8};  ///< sample sizes N for the finite-sample crossover
  std::vector<double> spins;  ///< spins at the start of the HCS (units of the bulk rms spin) to follow to the end
};

/// The crossover in a sample of N spheres whose spins sit at their typical order statistics (docs/tail.md).
struct SampleCrossover {
  double size = 0;                    ///< N
  double expected_escapees = 0;       ///< N times the escape fraction
  double p_any = 0;                   ///< probability that at least one sphere escapes, 1 - exp(-N P)
  std::optional<double> crossover_tau;
  std::string reason;                 ///< why crossover_tau is empty
};

struct SpinnerAsymptote {
  double spin = 0;                     ///< start spin (units of the bulk rms spin at tau0)
  std::optional<double> final_spin;    ///< the spin it keeps for tau -> inf (same units); empty: it decays
  std::string reason;
};

struct TailTheory {
  /// null when the question has no answer here: mu = 0 without a floor (no spin is ever made), or a bulk without
  /// a stationary ratio (its own rotation outlasts translation), or a bulk that does not cool. `reason` says which.
  std::optional<bool> escapes;
  std::string reason;
  double k = 0;              ///< the bulk's stationary R/T
  double a_T = 0;            ///< reduced cooling rate of the bulk at k: dT/dtau = a_T T^{3/2}
  double tau0 = 0, T0 = 0;   ///< where the theory's HCS is reached from T = 1, R = 0 (R/T within 1 % of k)
  double rms_spin0 = 0;      ///< bulk rms spin sqrt(3 R/I) at tau0
  LargeSpinLimit limit;
  double growth = 0;         ///< kappa: d ln s/dl of a large spin relative to sqrt(T), l = int sqrt(T) dtau; > 0 escapes
  std::optional<double> threshold;          ///< units of the bulk rms spin
  double escape_fraction = 0;               ///< share of a Maxwellian at tau0 above the threshold
  std::optional<double> energy_share0;      ///< escaped rotational energy kept for tau -> inf over the bulk's at tau0
  std::optional<double> crossover_tau;      ///< infinite sample (self-averaging escaped energy)
  std::string crossover_reason;
  std::vector<SampleCrossover> samples;
  std::vector<SpinnerAsymptote> spinners;
  int quadratures = 0;       ///< tagged_spin_rates evaluations used
};

/// Throws InvalidParameter for a bad material or options.
TailTheory tail_theory(const Material& m, const TailOptions& opt = {});

/// The tail theory over the rough phase of a phase diagram (roughcool phase --escape, docs/phase.md): one point per
/// point of a phase line and friction value above that point's mu2, and one at mu = inf.
struct EscapePoint {
  double eps = 0, beta0 = 0, q = 0.4;
  double mu1 = 0, mu2 = 0;  ///< the phase line at this point
  double mu = 0;            ///< > mu2: the rough phase of Eq. (23); inf = constant beta0
  TailTheory tail;          ///< tail_theory with the one sample size of rough_phase_escape
  /// A typical sample of the size holds an escapee whose energy overtakes the bulk's: the rough phase's constant R/T
  /// is then only an intermediate asymptote of that sample.
  bool intermediate_asymptote() const { return !tail.samples.empty() && tail.samples.front().crossover_tau.has_value(); }
};

/// For each point of `line` and each value of `mu` above its mu2 (then mu = inf), tail_theory of that material
/// (beta_min = -1: the phase lines are those of Eq. (23), which has no floor) with the one sample size `size`.
/// Costs about 0.25 s of one core per point; the points are shared among `threads` threads (0: one per core).
/// Throws InvalidParameter: size outside [1, 1e15], a mu not in (0, inf).
std::vector<EscapePoint> rough_phase_escape(const std::vector<FoldPoint>& line, const std::vector<double>& mu,
                                            double size, unsigned threads = 0);

/// The number of points rough_phase_escape evaluates for `line` and `mu` (to announce its cost before).
std::size_t rough_phase_escape_points(const std::vector<FoldPoint>& line, const std::vector<double>& mu);

/// Adds to `p` what produced a table of rough_phase_escape over the grid mu = mu_max j / mu_points (j = 1 ..
/// mu_points) with sample size `size` (roughcool phase --escape and its Python function): N, mu_max, mu_points,
/// escape_model, escape_method and missing_value (how values that do not exist are written).
void set_escape_provenance(Provenance& p, double size, double mu_max, int mu_points);

namespace detail {
/// tagged_spin_rates at T = 1, bath ratio k = R/T, spin s, without validation (what tail_theory calls).
SpinRates tagged_spin_rates_reduced(const Material& m, double k, double s);
}  // namespace detail

}  // namespace roughcool
