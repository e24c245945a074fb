#pragma once
// Cooling curves T(tau), R(tau) of the homogeneous cooling state: Eq. (18) integrated over many decades,
// and the cheaper models that are enough for some scenes (exact smooth spheres, the small-mu expansion (20)-(21)).
#include <span>
#include <string_view>
#include <vector>

#include "roughcool/theory/enum_names.hpp"
#include "roughcool/theory/integrators.hpp"
#include "roughcool/theory/material.hpp"
#include "roughcool/theory/provenance.hpp"
#include "roughcool/theory/small_mu.hpp"  // haff_temperature, used with the small_mu and smooth models

namespace roughcool {

enum class CoolingModel {
  full,       ///< Eq. (18), closed form of hcs_rates.hpp, integrated numerically
  small_mu,   ///< Eqs. (20)-(21) (small_mu.hpp): Haff's law for T (exact), Eq. (21) for R; leading order in delta
  smooth,     ///< Haff's law for T, R constant: exact when mu = 0 and there is no beta_min floor
  automatic,  ///< the cheapest of smooth, small_mu, full whose a-priori error bound meets the tolerance
};
template <>
struct EnumNames<CoolingModel> {
  static constexpr std::string_view parameter = "model";
  static constexpr std::array table{EnumName{CoolingModel::full, "full"}, EnumName{CoolingModel::small_mu, "small-mu"},
                                    EnumName{CoolingModel::smooth, "smooth"}, EnumName{CoolingModel::automatic, "auto"}};
};

struct CoolingOptions {
  CoolingModel model = CoolingModel::full;
  OdeMethod method = OdeMethod::gsl_rk8pd;  ///< fastest here at every tolerance (docs/bench/cooling.md)
  double rtol = 1e-10;       ///< requested relative accuracy of T and R
  /// Local absolute tolerance on the integration variables ln T and ln(R/T) (a per-step relative tolerance on T
  /// and R). 0 = derived from rtol with the calibrated factor of each method (docs/theory.md).
  double atol = 0.0;
  double rk4_step = 1e-2;    ///< rk4: fixed step in s = ln(sqrt(T0) tau) (small-mu model: ln(1 + sqrt(T0) tau))
  long max_steps = 10'000'000;
};

struct CoolingPoint {
  double tau = 0, T = 0, R = 0;
};

struct CoolingResult {
  std::vector<CoolingPoint> points;
  CoolingModel model = CoolingModel::full;  ///< the model actually used (resolves automatic)
  double model_error_bound = 0;  ///< a-priori bound on the relative error of T and R against the full Eq. (18)
  OdeStats stats;
  bool rotation_identically_zero = false;  ///< R0 = 0 and the material produces no rotation (mu = 0, no floor)
  /// Full model: the time from which the curve is the fixed-point solution in closed form (R/T constant, T on
  /// Haff's law), because R/T had reached a stable fixed point to within 1 % of rtol; inf if it never did.
  double fixed_point_from_tau = infinity;
};

/// A-priori bound on the relative deviation of a model's T and R from those of Eq. (18) over [0, tau_max],
/// from the largest relative difference of their rates (see docs/theory.md). 0 for the full model; +inf where the
/// model does not apply (e.g. small_mu or smooth with R0 = 0 while the material produces rotation).
double model_error_bound(CoolingModel model, const Material& m, double T0, double R0, double tau_max);

/// Largest R0/T0 cool() accepts: above it the heating of T by a rotational reservoir R0 >> T0 happens within
/// less than one rounding step of ln tau.
inline constexpr double max_initial_ratio = 1e30;
/// Most output times of one cool() or log_spaced() call: 1e6 points are 24 MB, and `roughcool cool` takes a few
/// seconds to write them.
inline constexpr std::size_t max_output_times = 1'000'000;

/// Tightest rtol cool() accepts with each method. Below it the local tolerance reaches the rounding of ln T (a few
/// ulps of |ln T| ~ 30) and the global error stops falling: measured against the closed forms of smooth spheres and
/// of the conservative limit and against gsl-rk8pd at 1e-13 in six scenes to tau = 1e8 and 1e30 (docs/theory.md),
/// the largest error/rtol is 0.98 (cvode-bdf at 2e-11), 0.90 (cvode-adams at 1e-12), 0.55 (gsl-msbdf at 1e-11) and
/// 0.16 (gsl-rk8pd at 1e-13), while a step tighter each misses rtol (by 1.1-2.6 times). rk4 has a fixed step and no
/// error control; its rtol only sets the model choice (CoolingModel::automatic) and the fixed-point hand-over.
double min_rtol(OdeMethod method);

/// Integrates from (T0, R0) at tau = 0 and returns the state at each tau in tau_out (strictly increasing, >= 0).
/// Throws InvalidParameter for T0 outside (0, inf), R0 outside [0, 1e30 T0], rtol outside [min_rtol(method), 0.5], and where T or R at an output time
/// would leave the range of a double ([1e-307, 1e307]); a fixed point of R/T reached on the way is followed in
/// closed form from there (CoolingResult::fixed_point_from_tau).
/// Full model variables: s = ln(sqrt(T0) tau), X = ln T, Y = ln(R/T), started from a Taylor series at
/// tau = 1e-7/sqrt(T0); see docs/theory.md for why.
CoolingResult cool(const Material& m, double T0, double R0, std::span<const double> tau_out,
                   const CoolingOptions& o);

/// Collisions per particle from tau = 0 to tau in the homogeneous cooling state of Eq. (18) started at (T0, R0): a
/// particle collides (3/4) sqrt(T) times per unit tau (the Enskog frequency 4 sqrt(pi) a^2 n g(a) sqrt(T/m) over
/// nu = (16/3) sqrt(pi/m) a^2 n g(a)), integrated along cool() to about 1e-5. What a simulation of that state costs:
/// friction makes it far less than Haff's law with eps alone where eps is close to 1. Where cool() refuses the
/// inputs, Haff's law with eps is used.
double hcs_collisions_per_particle(const Material& m, double T0, double R0, double tau);

/// How the packing fraction enters Eq. (18), as every cooling output records it (key phi_reading).
inline constexpr const char* cooling_packing_fraction_note =
    "the packing fraction does not enter: tau = nu sqrt(T_tr(0)) t is the paper's time unit, and the Enskog factor "
    "g(a) of nu = (16/3) sqrt(pi/m) a^2 n g(a) holds all the density; a given phi only turns tau into t";

/// What made a cooling curve (command "cool"): the material, T0, R0, the model asked for and the one used with
/// its error bound, the method, tolerances, integration variables and the work done.
Provenance cooling_provenance(const Material& m, double T0, double R0, const CoolingOptions& o,
                              const CoolingResult& r);

/// n points log-spaced from tau_min to tau_max (2 <= n <= max_output_times, 0 < tau_min < tau_max).
std::vector<double> log_spaced(double tau_min, double tau_max, int n);


}  // namespace roughcool
