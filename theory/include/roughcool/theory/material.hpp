#pragma once
// The Walton model parameters of Herbst, Huthmann & Zippelius (2000), Sec. 2 and Sec. 4.
#include <cmath>
#include <limits>

namespace roughcool {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

/// Material parameters of the collision model. Units: mass m = 1; I = q m a^2 / 4.
struct Material {
  double eps = 0.9;         ///< normal restitution, [0, 1]
  double mu = 0.5;          ///< Coulomb friction coefficient, [0, inf]; inf = constant beta0
  double beta0 = 0.5;       ///< tangential restitution of sticking contacts, (-1, 1]
  double beta_min = -1.0;   ///< floor on beta (surface roughness, Fig. 10), [-1, beta0]; -1 = no floor
  double q = 0.4;           ///< 4 I / (m a^2), [min_q, 2/3]; 0.4 for homogeneous spheres
};

/// Smallest q a Material may have (validate()).
inline constexpr double min_q = 1e-12;

/// Throws InvalidParameter naming the first parameter outside its range.
void validate(const Material& m);

/// eta = q (1 + beta) / (2 (1 + q)), the tangential impulse factor of Eq. (4).
inline double eta_of_beta(double beta, double q) { return q * (1.0 + beta) / (2.0 * (1.0 + q)); }
inline double beta_of_eta(double eta, double q) { return 2.0 * (1.0 + q) * eta / q - 1.0; }

inline double eta0(const Material& m) { return eta_of_beta(m.beta0, m.q); }
inline double eta_min(const Material& m) { return eta_of_beta(m.beta_min, m.q); }

}  // namespace roughcool
