#pragma once
// The first Sonine approximation of the homogeneous cooling state for the Walton rule (Coulomb friction): the
// translational and rotational temperatures T, R and the three fourth-degree cumulants a20, a02, a11.
// Derivation and checks: docs/sonine.md.
//
// Cumulants, in the notation of the constant-beta Sonine theories (Santos, Kremer & dos Santos, Phys. Fluids 23,
// 030604 (2011); Vega Reyes, Santos & Kremer, Phys. Rev. E 89, 020202(R) (2014); Megias & Santos 2023), with
// c = v / sqrt(2 T_tr / m), w = omega / sqrt(2 T_rot / I):
//     a20 = (4/15) <c^4> - 1,   a02 = (4/15) <w^4> - 1,   a11 = (4/9) <c^2 w^2> - 1,
// the coefficients of the distribution truncated after the fourth-degree isotropic Sonine polynomials,
//     f = f_M(c) f_M(w) [1 + a20 S2(c^2) + a02 S2(w^2) + a11 S1(c^2) S1(w^2)],
//     S1(x) = 3/2 - x,  S2(x) = 15/8 - 5x/2 + x^2/2.
// (The pseudo-isotropic term in (c . w)^2 - c^2 w^2 / 3 of those papers is not carried here.)
//
// Units as in hcs_rates.hpp: mass 1, diameter 1, T = T_tr/T_tr(0), R = T_rot/T_tr(0), tau = nu sqrt(T_tr(0)) t;
// theta = R/T (the papers' T_rot/T_tr), alpha = R/(q T) (the paper's ratio of Eq. (18)).
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "roughcool/theory/integrators.hpp"
#include "roughcool/theory/material.hpp"
#include "roughcool/theory/provenance.hpp"

namespace roughcool {

/// The three fourth-degree cumulants.
struct SonineCumulants {
  double a20 = 0, a02 = 0, a11 = 0;
};

/// Accuracy controls of the Sonine theory.
struct SonineOptions {
  /// Relative tolerance of each impact-angle moment (adaptive Gauss-Legendre on the pieces between the kinks of
  /// eta; every moment has a non-negative integrand, so this is a true relative error). [1e-14, 1e-2].
  double rel_tol = 1e-12;
};

/// The moments whose rates are computed: sphere 1's v^2, omega^2, v^4, omega^4 and v^2 omega^2.
enum class SonineMoment { v2 = 0, w2, v4, w4, v2w2 };

/// Collisional rates of change per unit tau at T = 1 and R = q alpha, in the Sonine approximation: linear in the
/// cumulants, rate(psi) = J[psi][0] + a20 J[psi][1] + a02 J[psi][2] + a11 J[psi][3].
struct SonineMoments {
  std::array<std::array<double, 4>, 5> J{};
  double alpha = 0;
  double rel_error = 0;  ///< largest relative error estimate of the impact-angle moments
  int pieces = 0;        ///< smooth pieces the impact-angle range was cut into (after bisection)
  double rate(SonineMoment m, const SonineCumulants& a) const {
    const auto& j = J[static_cast<int>(m)];
    return j[0] + a.a20 * j[1] + a.a02 * j[2] + a.a11 * j[3];
  }
};

/// The collisional moments by quadrature over the Walton rule (CollisionRule::eta over the impact geometry).
/// alpha in [0, 1e8]. Throws InvalidParameter for a bad material, alpha or options; SolverFailure if the
/// quadrature does not reach its tolerance.
SonineMoments sonine_moments(const Material& m, double alpha, const SonineOptions& opt = {});

/// The closure's flow in s = int sqrt(T) dtau at (alpha, a), keeping the products of cumulants that the moment
/// algebra produces (what trajectories integrate).
struct SonineFlow {
  double rho_T = 0;   ///< d ln T / ds = rho_T (dT/dtau = rho_T T^{3/2})
  double rho_R = 0;   ///< dR/dtau = rho_R T^{3/2}
  double dalpha = 0;  ///< d alpha / ds
  SonineCumulants da; ///< d a / ds
};
SonineFlow sonine_flow(const SonineMoments& mo, double q, const SonineCumulants& a);

/// Largest |a| for which the truncated expansion is taken to describe the state: beyond it a fourth moment differs
/// from its Gaussian value by more than 100 % and the closure breaks.
inline constexpr double sonine_cumulant_bound = 1.0;

/// The stationary (scaling) state of the linearised theory: theta and a constant, all products of cumulants dropped
/// (at fixed alpha the three cumulant equations are linear; theta is a zero of the remaining equation).
struct SonineStationary {
  std::optional<double> theta;       ///< R/T; empty: no stationary state or no spin
  std::optional<double> a20, a02, a11;
  std::string reason;                ///< why a value is empty
  bool closure_breaks = false;       ///< no stationary state, or a cumulant beyond sonine_cumulant_bound
  std::string closure_reason;
  std::optional<double> unstable_theta;  ///< an unstable zero (the next one in the intermediate phase), if any
  std::optional<double> gaussian_theta;  ///< the same equation with a = 0 (the two-temperature Maxwellian theory)
  std::optional<double> cooling_rate;    ///< -d ln T/ds at the stationary state, with the cumulants
  /// Largest real part of the eigenvalues of the linearised flow in (ln alpha, a20, a02, a11) at the state (< 0:
  /// it attracts). A zero where it is > 0 is not reported as the state: the closure breaks there.
  std::optional<double> growth_rate;
  int evaluations = 0;                   ///< sonine_moments calls
  double rel_error = 0;                  ///< largest quadrature error estimate met
};
SonineStationary sonine_stationary(const Material& m, const SonineOptions& opt = {});

/// Start of a trajectory: T(0) = 1 and R(0) = r0 > 0 with the given cumulants.
struct SonineStart {
  double r0 = 1.0;  ///< (0, 1e6]
  SonineCumulants a;
};

struct SonineTrajectoryPoint {
  double tau = 0, T = 0, R = 0;
  SonineCumulants a;
};

struct SonineTrajectory {
  std::vector<SonineTrajectoryPoint> points;
  std::optional<double> breakdown_tau;  ///< first output time at which a cumulant left the bound (integration stops)
  std::string reason;
  OdeStats stats;
};

/// Integrates the closure (sonine_flow in tau) from tau = 0 and reports it at each tau (strictly increasing,
/// in [0, 1e12]). Stops after the first output where |a| > sonine_cumulant_bound.
SonineTrajectory sonine_trajectory(const Material& m, const SonineStart& start, std::span<const double> taus,
                                   const SonineOptions& opt = {}, const OdeOptions& ode = {});

/// Throws InvalidParameter unless the options are in range.
void validate(const SonineOptions& opt);

/// The fields of a stationary state as `roughcool sonine --json` writes them (and the Python function returns them):
/// theta, a20, a02, a11, reason, closure_breaks, closure_reason, gaussian_theta, unstable_theta, cooling_rate,
/// growth_rate; null where a value is empty.
nlohmann::ordered_json sonine_json(const SonineStationary& s);
/// What produced a stationary state: command "sonine", material, model, method, tolerance and work.
Provenance sonine_provenance(const Material& m, const SonineOptions& opt, const SonineStationary& s);
/// What produced a trajectory: the same with its start and whether the closure held (closure, breakdown_tau).
Provenance sonine_provenance(const Material& m, const SonineOptions& opt, const SonineStart& start,
                             const SonineTrajectory& t);
/// The closure of a trajectory in words: "holds", or why it broke.
std::string closure_text(const SonineTrajectory& t);

}  // namespace roughcool
