#pragma once
// The Enskog factor of the paper's collision frequency: Eq. (19), the Carnahan-Starling pair correlation at
// contact. It turns the paper's time unit tau = nu sqrt(T_tr(0)) t, nu = (16/3) sqrt(pi/m) a^2 n g(a), into time at
// a given packing fraction; the event-driven engine, the shear-instability length and the derivation use it.

namespace roughcool {

/// Carnahan-Starling pair correlation at contact, g(a) = (1 - phi/2)/(1 - phi)^3 (Eq. (19)), phi in [0, 1).
inline double carnahan_starling_g(double phi) { return (1.0 - 0.5 * phi) / ((1.0 - phi) * (1.0 - phi) * (1.0 - phi)); }

}  // namespace roughcool
