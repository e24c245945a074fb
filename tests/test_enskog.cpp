// Tests of theory/enskog.hpp against independent routes: the Carnahan-Starling equation of state and the virial
// expansion of the hard-sphere contact value.
#include "roughcool/theory/enskog.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace roughcool;

TEST_CASE("enskog: Eq. (19) is the contact value of the Carnahan-Starling equation of state") {
  // Z = p/(n T) = (1 + phi + phi^2 - phi^3)/(1 - phi)^3 = 1 + 4 phi g(a) (the hard-sphere virial theorem).
  for (double phi : {1e-3, 0.0126, 0.101, 0.3, 0.5}) {
    const double Z = (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
    CHECK(carnahan_starling_g(phi) == Approx((Z - 1) / (4 * phi)).epsilon(1e-13));
  }
  // Low density: g = 1 + (5/2) phi + O(phi^2), the exact second virial coefficient of the contact value.
  CHECK(carnahan_starling_g(0.0) == 1.0);
  CHECK((carnahan_starling_g(1e-6) - 1) / 1e-6 == Approx(2.5).epsilon(1e-5));
}
