#pragma once
// Independent evaluation of the HCS rates, Eq. (18), by adaptive quadrature of the collision integral over
// Maxwellians in the impact angle gamma (paper, Appendix, the integral before Eq. (39)). It shares no algebra
// with the closed form in hcs_rates.hpp: eta(gamma) comes from the collision rule itself (CollisionRule::eta,
// which covers the beta_min floor), and the integrals are done numerically (GSL QAG, Gauss-Kronrod).
//
// With delta = gamma - pi/2 in [0, pi/2] (so |cos gamma| = sin delta, sin gamma = cos delta) the Appendix gives
//   (1/nu) dT_tr/dt  = T_tr^{3/2} [ -(1-eps^2)/2 N + 2 M2 - 2 M1/(1+alpha) ]
//   (1/nu) dT_rot/dt = T_tr^{3/2} [ 2 M2 / q - 2 alpha M1/(1+alpha) ]
// with the weight W(delta) = 2 (1+alpha)^2 sin(delta) cos(delta) / (1 + alpha sin^2 delta)^3 and the moments
//   N = int W sin^2(delta),  M1 = int W eta cos^2(delta),  M2 = int W eta^2 cos^2(delta)   (delta in [0, pi/2]).
// N = 1/2 exactly, which fixes the normalisation to Haff's law. Derivation: docs/rates.md.
#include <cstddef>

#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/material.hpp"

namespace roughcool {

/// Accuracy controls of the quadrature.
struct QuadratureOptions {
  /// Relative tolerance of each moment on each piece (GSL QAG, 61-point Gauss-Kronrod). GSL accepts no less than
  /// 50 DBL_EPSILON = 1.1e-14; its error estimate is pessimistic, the achieved error is ~1e-16 (docs/rates.md).
  double rel_tol = 1.2e-14;
  std::size_t limit = 100;  ///< bisections allowed per piece
};

/// The quadrature result: the rates, their three terms (same split as hcs_reduced_rate_terms) and the moments.
struct QuadratureRates {
  ReducedRates reduced;
  ReducedRateTerms terms;
  double N = 0, M1 = 0, M2 = 0;  ///< the moments defined above
  double rel_error = 0;          ///< largest Gauss-Kronrod error estimate of the three moments, relative to it
  int intervals = 0;             ///< subintervals between breakpoints
};

/// Reduced rates (a_T, a_R) at alpha = R/(qT) >= 0 by quadrature. Throws InvalidParameter for a bad material
/// or alpha, SolverFailure if GSL fails or a moment's error estimate exceeds 10 rel_tol.
/// GSL's error handler is process-wide: it is switched off for the duration of the call and restored after,
/// like the GSL integrators do, so do not run this concurrently with other GSL users in other threads.
QuadratureRates hcs_reduced_rates_quadrature(const Material& m, double alpha, const QuadratureOptions& opt = {});

}  // namespace roughcool
