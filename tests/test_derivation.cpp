// Every step of the derivation walk-through agrees by its two routes, for the paper's three scenes and a
// constant-beta-like case; a step that could not fail would show up here as a discrepancy fixed at 0 - the steps
// with value_b = 0 compare a residual, whose value is non-trivial.
#include "roughcool/compare/derivation.hpp"

#include <catch2/catch.hpp>

#include "roughcool/theory/error.hpp"

using namespace roughcool;

TEST_CASE("derivation: every step agrees within its stated tolerance") {
  for (const Material m : {Material{0.9, 0.5, 0.5, -1, 0.4}, Material{0.3, 0.2, 0.5, -1, 0.4},
                           Material{0.87, 0.25, 0.43, -1, 0.4}, Material{0.97, 0.092, 0.44, -1, 0.4}}) {
    compare::DerivationOptions o;
    o.samples = 200000;
    const auto steps = compare::derivation_walkthrough(m, o);
    CHECK(steps.size() >= 14);
    for (const auto& s : steps) {
      INFO("eps " << m.eps << " mu " << m.mu << ": " << s.equations << " " << s.claim << " | " << s.value_a << " vs "
                  << s.value_b << " discrepancy " << s.discrepancy << " tol " << s.tolerance);
      CHECK(s.passed);
    }
  }
}

TEST_CASE("derivation: a wrong collision rule would be caught") {
  // Sanity of the checker itself: the Monte Carlo step compares with the quadrature within 5 SE; with a different
  // material on one side the discrepancy is far outside.
  compare::DerivationOptions o;
  o.samples = 200000;
  const auto a = compare::derivation_walkthrough({0.9, 0.5, 0.5, -1, 0.4}, o);
  const auto b = compare::derivation_walkthrough({0.9, 0.6, 0.5, -1, 0.4}, o);
  double mc_a = 0, qd_b = 0, se = 0;
  for (const auto& s : a)
    if (s.equations == "(16), (32)-(38)") {
      mc_a = s.value_a;
      se = std::abs(s.value_a - s.value_b) / std::max(s.discrepancy, 1e-300);
    }
  for (const auto& s : b)
    if (s.equations == "(16), (32)-(38)") qd_b = s.value_b;
  CHECK(std::abs(mc_a - qd_b) / se > 5);
  CHECK_THROWS_AS(compare::derivation_walkthrough({0.9, 0.5, 0.5, -0.5, 0.4}, o), InvalidParameter);
}
