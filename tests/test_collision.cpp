// The Walton rule, Eqs. (3)-(7): every property is checked from its definition on random contacts.
#include "roughcool/theory/collision.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/random.hpp"

using namespace roughcool;

namespace {

Vec3 normal_vec(RandomStream& r) { return {r.normal(), r.normal(), r.normal()}; }

// A random approaching contact: unit normal n and a state with n.g < 0.
PairState random_contact(RandomStream& r, Vec3& n, double a) {
  for (;;) {
    n = normal_vec(r).normalized();
    PairState p{normal_vec(r), normal_vec(r), 3.0 * normal_vec(r), 3.0 * normal_vec(r)};
    if (n.dot(contact_velocity(p, n, a)) < 0) return p;
  }
}

double kinetic_energy(const PairState& p, double q, double a) {
  const double inertia = q * a * a / 4.0;  // mass 1
  return 0.5 * (p.v1.squaredNorm() + p.v2.squaredNorm()) + 0.5 * inertia * (p.w1.squaredNorm() + p.w2.squaredNorm());
}

// Angular momentum about the contact point c = (r1 + r2)/2: r1 - c = (a/2) n, r2 - c = -(a/2) n.
Vec3 angular_momentum_about_contact(const PairState& p, const Vec3& n, double q, double a) {
  const double inertia = q * a * a / 4.0;
  return 0.5 * a * n.cross(p.v1) - 0.5 * a * n.cross(p.v2) + inertia * (p.w1 + p.w2);
}

}  // namespace

TEST_CASE("collision: restitution, conservation laws and the energy-loss formula on random contacts") {
  RandomStream rng(20001119, 1);
  const std::vector<Material> materials = {
      {0.9, 0.5, 0.5, -1.0, 0.4}, {0.3, 0.2, 0.5, -1.0, 0.4}, {0.0, 3.0, 1.0, -1.0, 0.25},
      {1.0, infinity, 1.0, -1.0, 0.4}, {0.87, 0.25, 0.43, -0.5, 0.4}, {0.5, 0.05, -0.9, -0.95, 0.6}};
  const double a = 1.7;
  for (const auto& mat : materials) {
    const CollisionRule rule(mat);
    for (int i = 0; i < 2000; ++i) {
      Vec3 n;
      PairState p = random_contact(rng, n, a);
      const PairState before = p;
      const Vec3 g = contact_velocity(p, n, a);
      const auto out = rule.apply(p, n, a);
      const Vec3 g2 = contact_velocity(p, n, a);
      const double scale = g.norm();
      // Eq. (1) and Eq. (2)
      CHECK(std::abs(n.dot(g2) + mat.eps * n.dot(g)) <= 1e-13 * scale);
      CHECK((n.cross(g2) + out.beta * n.cross(g)).norm() <= 1e-13 * scale);
      // beta within its allowed range and on the branch of Eq. (7)
      CHECK(out.beta <= mat.beta0 + 1e-15);
      CHECK(out.beta >= mat.beta_min - 1e-15);
      // momentum, and angular momentum about the contact point
      CHECK(((p.v1 + p.v2) - (before.v1 + before.v2)).norm() <= 1e-13 * scale);
      CHECK((angular_momentum_about_contact(p, n, mat.q, a) - angular_momentum_about_contact(before, n, mat.q, a))
                .norm() <= 1e-13 * scale * a);
      // equal spheres, opposite contact arms and opposite impulses: equal torques, so w1 - w2 is unchanged (why
      // DSMC needs 3 spheres or more for the spin about the mean to change)
      CHECK(((p.w1 - p.w2) - (before.w1 - before.w2)).norm() <= 1e-13 * (before.w1 - before.w2).norm() + 1e-13 * scale / a);
      // the energy-loss formula against the kinetic energies
      const double dE = kinetic_energy(p, mat.q, a) - kinetic_energy(before, mat.q, a);
      const double E = kinetic_energy(before, mat.q, a);
      CHECK(std::abs(dE - out.energy_change) <= 1e-13 * E);
      CHECK(out.energy_change <= 0.0);
    }
  }
}

TEST_CASE("collision: mu = 0 is smooth, mu = inf is constant beta0") {
  RandomStream rng(7, 2);
  const CollisionRule smooth({0.8, 0.0, 0.6, -1.0, 0.4});
  const CollisionRule rough({0.8, infinity, 0.6, -1.0, 0.4});
  for (int i = 0; i < 500; ++i) {
    Vec3 n;
    PairState p = random_contact(rng, n, 1.0);
    PairState p2 = p;
    const PairState before = p;
    CHECK(smooth.apply(p, n).beta == -1.0);
    CHECK(p.w1 == before.w1);  // no tangential impulse at all
    CHECK(p.w2 == before.w2);
    CHECK(rough.apply(p2, n).beta == Approx(0.6).epsilon(1e-15));
  }
}

TEST_CASE("collision: beta(gamma) of Eq. (7) is continuous at gamma0 of Eq. (6) and follows Eq. (5) below it") {
  const Material mat{0.5, 0.3, 0.5, -1.0, 0.4};
  const CollisionRule rule(mat);
  // Eq. (6): cot(gamma0) = -q/(1+q) (1+beta0)/(1+eps) / mu
  const double cot0 = -mat.q / (1 + mat.q) * (1 + mat.beta0) / (1 + mat.eps) / mat.mu;
  const double gamma0 = std::numbers::pi / 2 + std::atan(-cot0);  // cot(gamma0) < 0, gamma0 in (pi/2, pi)
  REQUIRE(std::abs(1.0 / std::tan(gamma0) - cot0) < 1e-14);
  for (double d : {1e-3, 1e-6, 1e-9}) {
    // gamma > gamma0 (towards head-on) sticks; gamma < gamma0 (towards grazing) slides, continuously
    CHECK(rule.beta_at_angle(gamma0 + d) == Approx(mat.beta0).margin(1e-14));
    CHECK(rule.beta_at_angle(gamma0 - d) == Approx(mat.beta0).margin(10 * d));
    CHECK(rule.beta_at_angle(gamma0 - d) < mat.beta0);
  }
  // sliding side, Eq. (5): beta* = -1 - (1+q)/q (1+eps) mu cot(gamma)
  for (double gamma : {gamma0 - 0.1, gamma0 - 0.5, 1.6}) {
    const double expected = -1 - (1 + mat.q) / mat.q * (1 + mat.eps) * mat.mu / std::tan(gamma);
    CHECK(rule.beta_at_angle(gamma) == Approx(expected).epsilon(1e-13));
  }
  CHECK(rule.beta_at_angle(std::numbers::pi) == Approx(mat.beta0).epsilon(1e-15));   // head-on sticks
  CHECK(rule.beta_at_angle(std::numbers::pi / 2) == Approx(-1.0).margin(1e-15));     // grazing is smooth
}

TEST_CASE("collision: the beta_min floor clamps grazing contacts") {
  const CollisionRule rule({0.3, 0.2, 0.5, -0.6, 0.4});
  CHECK(rule.beta_at_angle(std::numbers::pi / 2 + 1e-6) == Approx(-0.6).epsilon(1e-15));  // grazing: floor
  CHECK(rule.beta_at_angle(std::numbers::pi - 1e-3) == Approx(0.5).epsilon(1e-15));        // head-on: beta0
}

TEST_CASE("collision: cohesion, Eq. (31), adds kappa |g_n|^(-1/5) to the sliding law") {
  const Material mat{0.3, 0.2, 0.5, -1.0, 0.4};
  const double kappa = 0.05;
  const CollisionRule rule(mat, Cohesion{kappa});
  // hand evaluation of Eq. (31) for a sliding contact
  const double gn = 0.01, gt = 2.0;
  const double beta = -1 + (1 + mat.q) / mat.q * mat.mu * ((1 + mat.eps) * gn + kappa * std::pow(gn, -0.2)) / gt;
  REQUIRE(beta < mat.beta0);
  CHECK(beta_of_eta(rule.eta(gn, gt), mat.q) == Approx(beta).epsilon(1e-14));
  // without cohesion a grazing contact would be nearly smooth; with it friction stays finite
  const CollisionRule coulomb(mat);
  CHECK(beta_of_eta(coulomb.eta(1e-8, 1.0), mat.q) < -0.999999);
  CHECK(beta_of_eta(rule.eta(1e-8, 1.0), mat.q) > -0.9);
}

TEST_CASE("collision: out-of-range parameters are rejected with their name") {
  CHECK_THROWS_AS(CollisionRule({1.5, 0.5, 0.5, -1, 0.4}), InvalidParameter);
  CHECK_THROWS_WITH(CollisionRule({0.5, -0.1, 0.5, -1, 0.4}), Catch::Contains("mu"));
  CHECK_THROWS_WITH(CollisionRule({0.5, 0.1, -1.0, -1, 0.4}), Catch::Contains("beta0"));
  CHECK_THROWS_WITH(CollisionRule({0.5, 0.1, 0.5, 0.6, 0.4}), Catch::Contains("beta_min"));
  CHECK_THROWS_WITH(CollisionRule({0.5, 0.1, 0.5, -1, 0.7}), Catch::Contains("q"));
  CHECK_THROWS_WITH(CollisionRule({std::nan(""), 0.1, 0.5, -1, 0.4}), Catch::Contains("eps"));
  CHECK_THROWS_WITH(CollisionRule({0.5, 0.1, 0.5, -1, 0.4}, Cohesion{-1}), Catch::Contains("cohesion"));
}
