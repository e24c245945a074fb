#pragma once
// The small-friction expansion, Eqs. (20)-(22) of Herbst, Huthmann & Zippelius (2000): Eq. (18) to leading order in
// delta = pi - gamma0 (mu -> 0, gamma0 of Eq. (6) close to pi), in the dimensionless units of hcs_rates.hpp.
//   (20)  dT/dtau = -(1-eps^2)/4 T^{3/2}                       (Haff's law: the spin does not feed back on T)
//   (21)  dR/dtau = -K T R / sqrt(T + R/q),  K = pi delta (1+beta0) / (8 (1+q))
//   (22)  sqrt(R(tau)) = const + C / tau,  C = 4 (1+beta0) pi delta sqrt(q) / ((1-eps^2)^2 (1+q))   (late times)
// cool() with CoolingModel::small_mu integrates (21) on the exact solution of (20); derivation and the a-priori error
// bound against Eq. (18) are in docs/theory.md.
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/material.hpp"

namespace roughcool {

/// delta = pi - gamma0 in (0, pi/2] (gamma0 of Eq. 6), from tan(delta) = 1/|cot gamma0| without cancellation.
double small_mu_delta(const Material& m);

/// K of Eq. (21): pi delta (1 + beta0) / (8 (1 + q)).
double small_mu_K(const Material& m);

/// Eqs. (20)-(21) as reduced rates at alpha = R/(qT): a_T = -(1-eps^2)/4, a_R = -K q alpha / sqrt(1 + alpha).
ReducedRates small_mu_reduced_rates(const Material& m, double alpha);

/// C of Eq. (22): the late-time approach sqrt(R) = const + C/tau to the plateau of the smooth phase.
double small_mu_plateau_coefficient(const Material& m);

/// Eq. (20) integrated (Haff's law, exact for smooth spheres): T = T0 / (1 + (1-eps^2) sqrt(T0) tau / 8)^2.
double haff_temperature(double eps, double T0, double tau);

}  // namespace roughcool
