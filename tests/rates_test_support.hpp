#pragma once
// Small helpers shared by the tests of the three rate routes (closed form, quadrature, Monte Carlo).
#include <algorithm>
#include <cmath>

#include "roughcool/theory/hcs_rates.hpp"

namespace roughcool::test {

inline Material make(double eps, double mu, double beta0, double beta_min = -1.0, double q = 0.4) {
  return Material{eps, mu, beta0, beta_min, q};
}

/// The largest of the three terms of a rate: the scale of its intrinsic cancellation.
inline double max_abs(const RateTerms& t) {
  return std::max({std::abs(t.normal), std::abs(t.production), std::abs(t.friction)});
}

}  // namespace roughcool::test
