#pragma once
// The shear (vortex) instability of the homogeneous cooling state: the critical box length L_c above which a
// transverse velocity mode of the smallest wave number 2 pi / L grows relative to the thermal velocity
// (Goldhirsch & Zanetti, Phys. Rev. Lett. 70, 1619 (1993); Brey, Ruiz-Montero & Cubero, Europhys. Lett. 48, 359
// (1999); Garzó, Phys. Rev. E 72, 021106 (2005); for rough spheres Garzó, Santos & Kremer, Phys. Rev. E 97, 052901
// (2018), who use the transport coefficients of Kremer, Santos & Garzó, Phys. Rev. E 90, 022205 (2014); the
// rough-sphere shear-stress relaxation rate here is derived in docs/theory.md and checked by Monte Carlo, not taken
// from those papers).
//
// Linearised Navier-Stokes hydrodynamics: a transverse velocity u_perp(k) obeys rho du/dt = -eta k^2 u, while the
// thermal velocity decays as sqrt(T_tr), d ln sqrt(T_tr)/dt = -zeta/2. The scaled mode u/sqrt(T_tr) grows for
//     k < k_c = sqrt(m n zeta / (2 eta)),   L_c = 2 pi / k_c,
// independent of T_tr (eta and zeta both scale as sqrt(T_tr)). Reduced units (a = diameter, m = 1):
//     nu0 = (16/5) sqrt(pi) n a^2 sqrt(T_tr/m),  eta0 = (5/16) sqrt(m T_tr/pi) / a^2,  zeta* = zeta/nu0,
//     eta* = eta/eta0,  so  k_c a = n a^3 sqrt((128 pi/25) zeta*/eta*).
// Details, the derivation of the rough-sphere shear-stress relaxation rate and the approximations: docs/theory.md,
// "Shear instability".
#include <cstdint>
#include <optional>
#include <string>

#include "roughcool/theory/material.hpp"
#include "roughcool/theory/provenance.hpp"

namespace roughcool {

/// Side of the periodic cube holding N spheres of diameter 1 at packing fraction phi: (N pi / (6 phi))^(1/3).
double box_side(std::uint64_t N, double phi);

/// The critical length and the quantities it is made of (all at the ratio `ratio` = T_rot/T_tr).
struct ShearInstability {
  double phi = 0;            ///< packing fraction
  double chi = 1;            ///< Carnahan-Starling chi(phi)
  double ratio = 0;          ///< T_rot / T_tr used for the cooling rate and the viscosity
  double zeta_star = 0;      ///< cooling rate of T_tr over nu0 (Enskog: chi times the Boltzmann rate)
  double nu_eta_star = 0;    ///< collisional relaxation rate of the shear stress over nu0 (Enskog: times chi)
  double eta_kinetic_star = 0;  ///< kinetic part of the shear viscosity over eta0
  double eta_star = 0;       ///< Enskog shear viscosity over eta0 (kinetic and collisional transfer)
  double kc_per_density = 0; ///< k_c / (n a^2) = sqrt((128 pi/25) zeta*/eta*): finite also for phi -> 0
  double k_c = 0;            ///< critical wave number, 1/a (0 when T_tr does not decay: no instability)
  double L_c = 0;            ///< 2 pi / k_c in diameters (inf when k_c = 0)
  /// True if the shear viscosity includes the tangential impulse (constant tangential restitution: mu = inf);
  /// false for Coulomb friction with finite mu, where the shear viscosity is that of smooth spheres and roughness
  /// enters through the cooling rate only.
  bool rough_viscosity = false;
  /// For finite mu > 0: L_c with the viscosity of constant beta0 (every contact sticking), the other bound of
  /// the viscosity's roughness correction; equal to L_c otherwise.
  double L_c_sticking = 0;
  std::string method;        ///< one line saying what was used
};

/// L_c at packing fraction phi in [0, 0.5) and ratio T_rot/T_tr in [0, 1e12]: Enskog (Carnahan-Starling) shear
/// viscosity in the first Sonine approximation with a Gaussian (Maxwellian) cooling state; phi = 0 is the
/// Boltzmann (dilute) limit, where L_c a n is finite (L_c itself is then infinite). The cooling rate is that of
/// hcs_rates.hpp (the Walton model with Coulomb friction, its beta_min floor included). Throws InvalidParameter
/// for a material, phi or ratio outside its range.
ShearInstability shear_instability(const Material& m, double phi, double ratio);

/// The ratio T_rot/T_tr of the late-time homogeneous cooling state: the stable stationary ratio of Eq. (23), or
/// none (no stable zero, or a beta_min floor, where Eq. (23) does not apply).
std::optional<double> hcs_stationary_ratio(const Material& m);

/// A simulation box of N spheres at packing fraction phi against L_c: L / L_c > 1 means the shear mode of the
/// smallest wave number grows (the homogeneous state goes unstable), L / L_c < 1 that the box suppresses it.
struct BoxShearStability {
  double L = 0;                            ///< box side, diameters
  std::optional<double> L_over_Lc_start;   ///< at the start of cooling (T_rot = 0); none for phi >= 0.5
  std::optional<double> L_over_Lc_hcs;     ///< at the stationary ratio of hcs_stationary_ratio(); none without one
  std::string why_no_hcs;                  ///< why L_over_Lc_hcs is empty
  std::string method;                      ///< ShearInstability::method
};
BoxShearStability box_shear_stability(const Material& m, std::uint64_t N, double phi);

/// Records b in p: box_length, L_over_Lc_start, L_over_Lc_hcs (a number, or a string saying why there is none) and
/// shear_instability (the method).
void record(Provenance& p, const BoxShearStability& b);

namespace detail {
/// Boltzmann shear-stress relaxation rate over nu0 in the first Sonine approximation, for a constant tangential
/// impulse factor b = q (1 + beta) / (2 (1 + q)) (b = 0: smooth spheres) at ratio T_rot/T_tr:
///     nu_eta* = (A + b) (2 - A - b) + b^2 ratio / (6 q),   A = (1 + eps)/2.
double nu_eta_boltzmann(double eps, double b, double q, double ratio);
}  // namespace detail

}  // namespace roughcool
