// detail/asymptotic_series.hpp: arctan(y)/y and its relatives against 50-digit values, across the switch
// between series and direct formulas (y = 1e-4 and y = 1/2) and out to y = 1e12.
#include "roughcool/theory/detail/asymptotic_series.hpp"

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <catch2/catch.hpp>
#include <cmath>

using mp = boost::multiprecision::cpp_bin_float_50;
using namespace roughcool::detail;

TEST_CASE("arctan(y)/y, its derivative and (1 - arctan(y)/y)/y^2 to a few ulps for y in [0, 1e12]") {
  CHECK(atan_over_y(0.0) == 1.0);
  CHECK(d_atan_over_y(0.0) == 0.0);
  CHECK(one_minus_atan_over_y_over_y2(0.0) == Approx(1.0 / 3.0).epsilon(1e-16));
  CHECK(atan_over_y(INFINITY) == 0.0);
  for (double l = std::log(1e-12); l < std::log(1e12); l += 0.0731) {
    const double y = std::exp(l);
    const mp Y(y), at = atan(Y) / Y;
    const double r0 = at.convert_to<double>();
    const double r1 = mp((Y / (1 + Y * Y) - atan(Y)) / (Y * Y)).convert_to<double>();
    const double r2 = mp((1 - at) / (Y * Y)).convert_to<double>();
    INFO("y = " << y);
    // Series: truncation < 1e-16 relative by construction; direct formulas: at most ~8 ulps after the mild
    // cancellation at y = 1/2 (a factor ~7 for d at/dy). 4e-15 = 18 ulps.
    CHECK(atan_over_y(y) == Approx(r0).epsilon(4e-15));
    CHECK(d_atan_over_y(y) == Approx(r1).epsilon(4e-15));
    CHECK(one_minus_atan_over_y_over_y2(y) == Approx(r2).epsilon(4e-15));
  }
}
