// Eqs. (20)-(22): the small-mu expansion of Eq. (18).
#include "roughcool/theory/small_mu.hpp"

#include <cmath>
#include <numbers>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/collision.hpp"  // abs_cot_gamma0, Eq. (6)

namespace roughcool {

double small_mu_delta(const Material& m) {
  validate(m);
  return std::atan2(1.0, abs_cot_gamma0(m));  // tan(delta) = 1/|cot gamma0|
}

double small_mu_K(const Material& m) {
  return std::numbers::pi * small_mu_delta(m) * (1.0 + m.beta0) / (8.0 * (1.0 + m.q));
}

ReducedRates small_mu_reduced_rates(const Material& m, double alpha) {
  validate_alpha(alpha);
  const double K = small_mu_K(m);
  return {-0.25 * (1.0 - m.eps * m.eps), -K * m.q * alpha / std::sqrt(1.0 + alpha)};
}

double small_mu_plateau_coefficient(const Material& m) {
  const double delta = small_mu_delta(m);
  const double haff = 1.0 - m.eps * m.eps;
  return 4.0 * (1.0 + m.beta0) * std::numbers::pi * delta * std::sqrt(m.q) / (haff * haff * (1.0 + m.q));
}

double haff_temperature(double eps, double T0, double tau) {
  const double d = 1.0 + (1.0 - eps * eps) * std::sqrt(T0) * tau / 8.0;
  return T0 / (d * d);
}

}  // namespace roughcool
