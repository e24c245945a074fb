#include "roughcool/theory/shear_instability.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/enskog.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_rates.hpp"

namespace roughcool {

double box_side(std::uint64_t N, double phi) {
  return std::cbrt(static_cast<double>(N) * std::numbers::pi / (6.0 * phi));
}

namespace detail {

double nu_eta_boltzmann(double eps, double b, double q, double ratio) {
  const double s = 0.5 * (1.0 + eps) + b;
  return s * (2.0 - s) + b * b * ratio / (6.0 * q);
}

}  // namespace detail

namespace {

struct Viscosity {
  double nu_eta_star, eta_kinetic_star, eta_star;
};

// Enskog shear viscosity over eta0 in the first Sonine approximation with a Gaussian reference state (Garzó &
// Dufty, Phys. Rev. E 59, 5895 (1999), with a2 = 0; Garzó 2005): kinetic part from the relaxation rate chi nu_eta*,
// collisional transfer as for smooth spheres.
Viscosity enskog_viscosity(double eps, double b, double q, double ratio, double phi, double chi, double zeta_star) {
  Viscosity v{};
  v.nu_eta_star = chi * detail::nu_eta_boltzmann(eps, b, q, ratio);
  const double pc = phi * chi, e1 = 1.0 + eps;
  v.eta_kinetic_star = (1.0 - 0.4 * e1 * (1.0 - 3.0 * eps) * pc) / (v.nu_eta_star - 0.5 * zeta_star);
  const double gamma_star = 128.0 / (5.0 * std::numbers::pi) * phi * pc * e1;
  v.eta_star = v.eta_kinetic_star * (1.0 + 0.8 * pc * e1) + 0.6 * gamma_star;
  return v;
}

// k_c / (n a^2) from zeta* and eta*; 0 when T_tr does not decay.
double kc_per_density(double zeta_star, double eta_star) {
  return zeta_star > 0.0 ? std::sqrt(128.0 * std::numbers::pi / 25.0 * zeta_star / eta_star) : 0.0;
}

double length_of(double kc_per_n, double phi) {
  const double k = kc_per_n * 6.0 * phi / std::numbers::pi;  // n a^3 = 6 phi / pi
  return k > 0.0 ? 2.0 * std::numbers::pi / k : infinity;
}

}  // namespace

ShearInstability shear_instability(const Material& m, double phi, double ratio) {
  validate(m);
  if (!(phi >= 0.0 && phi < 0.5)) throw InvalidParameter("phi", "[0, 0.5)", phi);
  if (!(ratio >= 0.0 && ratio <= 1e12)) throw InvalidParameter("ratio T_rot/T_tr", "[0, 1e12]", ratio);
  ShearInstability s;
  s.phi = phi;
  s.chi = carnahan_starling_g(phi);
  s.ratio = ratio;
  // dT/dtau = T^{3/2} a_T with tau = nu sqrt(T_tr(0)) t, nu = (16/3) sqrt(pi) a^2 n chi: zeta = -nu a_T sqrt(T), and
  // nu / nu0 = (5/3) chi.
  const ReducedRates r = hcs_reduced_rates(m, ratio / m.q);
  s.zeta_star = -(5.0 / 3.0) * s.chi * r.trans;
  const bool constant_beta = std::isinf(m.mu);
  const bool smooth = m.mu == 0.0;
  s.rough_viscosity = constant_beta;
  const double b = constant_beta ? eta0(m) : 0.0;
  const Viscosity v = enskog_viscosity(m.eps, b, m.q, ratio, phi, s.chi, s.zeta_star);
  s.nu_eta_star = v.nu_eta_star;
  s.eta_kinetic_star = v.eta_kinetic_star;
  s.eta_star = v.eta_star;
  s.kc_per_density = kc_per_density(s.zeta_star, s.eta_star);
  s.k_c = s.kc_per_density * 6.0 * phi / std::numbers::pi;
  s.L_c = length_of(s.kc_per_density, phi);
  if (constant_beta || smooth) {
    s.L_c_sticking = s.L_c;
  } else {
    const Viscosity w = enskog_viscosity(m.eps, eta0(m), m.q, ratio, phi, s.chi, s.zeta_star);
    s.L_c_sticking = length_of(kc_per_density(s.zeta_star, w.eta_star), phi);
  }
  s.method = fmt::format(
      "Navier-Stokes shear mode, k_c = sqrt(m n zeta/(2 eta)); Enskog shear viscosity, first Sonine approximation, "
      "Carnahan-Starling chi, collisional transfer of smooth spheres; {}; cooling rate of the Walton model (Eq. 18, "
      "Gaussian closure)",
      constant_beta ? "kinetic part with the constant tangential restitution beta0"
      : smooth      ? "smooth spheres"
                    : "kinetic part of smooth spheres (Coulomb friction: roughness enters through the cooling rate)");
  return s;
}

std::optional<double> hcs_stationary_ratio(const Material& m) {
  validate(m);
  if (m.beta_min > -1.0) return std::nullopt;
  if (m.mu == 0.0) return 0.0;  // no spin is made: R stays 0 from R(0) = 0
  const AsymptoticState st = asymptotic_state(m);
  for (const FixedPoint& z : st.zeros)
    if (z.stability == Stability::stable) return z.k;
  return std::nullopt;
}

BoxShearStability box_shear_stability(const Material& m, std::uint64_t N, double phi) {
  BoxShearStability b;
  b.L = box_side(N, phi);
  if (!(phi < 0.5)) {
    b.method = b.why_no_hcs = "not estimated: phi >= 0.5 is beyond the Enskog estimate";
    return b;
  }
  const ShearInstability start = shear_instability(m, phi, 0.0);
  b.L_over_Lc_start = b.L / start.L_c;  // 0 when L_c = inf
  b.method = start.method;
  if (const auto k = hcs_stationary_ratio(m))
    b.L_over_Lc_hcs = b.L / shear_instability(m, phi, *k).L_c;
  else
    b.why_no_hcs = m.beta_min > -1.0 ? "none: with a beta_min floor Eq. (23) does not apply"
                                     : "none: no stable stationary ratio T_rot/T_tr (rotational energy survives)";
  return b;
}

void record(Provenance& p, const BoxShearStability& b) {
  p.set("box_length", b.L);
  p.set("L_over_Lc_start", b.L_over_Lc_start ? Provenance::Json(*b.L_over_Lc_start) : Provenance::Json(b.method));
  p.set("L_over_Lc_hcs", b.L_over_Lc_hcs ? Provenance::Json(*b.L_over_Lc_hcs) : Provenance::Json(b.why_no_hcs));
  p.set("shear_instability", b.method);
}

}  // namespace roughcool
