#pragma once
// Small helpers shared by the tests of the three rate routes (closed form, quadrature, Monte Carlo).
#include <algorithm>
#include <cmath>

#include "fixtures.hpp"
#include "roughcool/theory/hcs_rates.hpp"

namespace roughcool::test {

/// The largest of the three terms of a rate: the scale of its intrinsic cancellation.
inline double max_abs(const RateTerms& t) {
  return std::max({std::abs(t.normal), std::abs(t.production), std::abs(t.friction)});
}

}  // namespace roughcool::test
