// The small-mu expansion, Eqs. (20)-(22): against the quadrature of the collision integral (an independent route
// to Eq. 18), and Eq. (22) against its derivation from Eqs. (20)-(21) and against the full cooling equations.
#include "roughcool/theory/small_mu.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_quadrature.hpp"
#include "roughcool/theory/collision.hpp"  // abs_cot_gamma0, Eq. (6)

using namespace roughcool;

TEST_CASE("small_mu: Eqs. (20)-(21) are the quadrature of Eq. (18) to leading order in delta") {
  for (double mu : {1e-3, 1e-5, 1e-7}) {
    const Material m{0.7, mu, 0.5, -1, 0.4};
    const double delta = small_mu_delta(m);
    CHECK(delta == Approx(std::numbers::pi - (std::numbers::pi / 2 + std::atan(abs_cot_gamma0(m)))).epsilon(1e-6));
    for (double alpha : {0.5, 10.0, 1e4}) {
      INFO("mu = " << mu << ", alpha = " << alpha);
      const auto approx = small_mu_reduced_rates(m, alpha);
      const auto exact = hcs_reduced_rates_quadrature(m, alpha).reduced;
      CHECK(approx.trans == Approx(exact.trans).epsilon(10 * delta));
      CHECK(approx.rot == Approx(exact.rot).epsilon(10 * delta));
    }
  }
}

TEST_CASE("small_mu: Eq. (22) follows from Eqs. (20)-(21) and matches the full equations at late times") {
  // Late times, R >> T: dR/dtau = -K sqrt(q) T sqrt(R) with T = 64/((1-eps^2)^2 tau^2) (Haff, T0 = 1), so
  // d sqrt(R)/dtau = -32 K sqrt(q) / ((1-eps^2)^2 tau^2): C = 32 K sqrt(q) / (1-eps^2)^2.
  const Material m{0.3, 1e-3, 0.5, -1, 0.4};
  const double C = small_mu_plateau_coefficient(m);
  CHECK(C == Approx(32 * small_mu_K(m) * std::sqrt(m.q) / std::pow(1 - m.eps * m.eps, 2)).epsilon(1e-14));
  CoolingOptions o;
  o.method = OdeMethod::gsl_rk8pd;
  o.rtol = 1e-13;
  const std::vector<double> taus{1e7, 2e7};
  const auto r = cool(m, 1.0, 1.0, taus, o);
  const double measured = (std::sqrt(r.points[0].R) - std::sqrt(r.points[1].R)) * 2 * 1e7;
  CHECK(measured == Approx(C).epsilon(5 * small_mu_delta(m)));
}

TEST_CASE("small_mu: Eq. (20) integrated is Haff's law, and bad input is refused by name") {
  CHECK(haff_temperature(0.9, 1.0, 0.0) == 1.0);
  // T^{-1/2} grows linearly with slope (1-eps^2)/8 sqrt(T0)/sqrt(T0) (d T^{-1/2}/dtau = (1-eps^2)/8).
  CHECK(1 / std::sqrt(haff_temperature(0.9, 4.0, 100.0)) == Approx(0.5 + 0.19 / 8 * 100).epsilon(1e-15));
  CHECK_THROWS_WITH(small_mu_reduced_rates(Material{0.9, 0.1, 0.5, -1, 0.4}, -1.0), Catch::Contains("alpha"));
  CHECK_THROWS_WITH(small_mu_K(Material{1.5, 0.1, 0.5, -1, 0.4}), Catch::Contains("eps"));
}
