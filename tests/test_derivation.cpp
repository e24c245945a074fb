// Every step of the derivation walk-through agrees by its two routes, for the paper's three scenes and a
// constant-beta-like case; a step that could not fail would show up here as a discrepancy fixed at 0 - the steps
// with value_b = 0 compare a residual, whose value is non-trivial.
#include "roughcool/compare/derivation.hpp"

#include <catch2/catch.hpp>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/collision.hpp"  // abs_cot_gamma0, Eq. (6)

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

// ---- Every step well posed at every allowed material ---------------------------------------------------------------

#include <ctime>
#include <cmath>
#include <numbers>
#include <random>

namespace {

// The extremes the walk through must survive, then random allowed materials (fixed seed) up to 200 sets.
std::vector<std::pair<Material, double>> allowed_sets() {
  std::vector<std::pair<Material, double>> sets;
  const Material base{0.9, 0.5, 0.5, -1, 0.4};
  for (const double mu : {0.0, 1e-12, 1e-8, 1e12, infinity}) sets.push_back({{0.9, mu, 0.5, -1, 0.4}, 0.3});
  for (const double q : {1e-12, 1e-6, 2.0 / 3}) sets.push_back({{0.9, 0.5, 0.5, -1, q}, 0.3});
  for (const double b : {-0.999999, 1.0}) sets.push_back({{0.9, 0.5, b, -1, 0.4}, 0.3});
  for (const double e : {0.0, 1.0}) sets.push_back({{e, 0.5, 0.5, -1, 0.4}, 0.3});
  // The conservative limit and its neighbours.
  sets.push_back({{1, infinity, 1, -1, 0.4}, 0.3});
  sets.push_back({{1, 0.5, 1, -1, 0.4}, 0.3});
  sets.push_back({{1, 0, 1, -1, 0.4}, 0.3});
  sets.push_back({{0, 1e-12, -0.999999, -1, 1e-12}, 0.3});
  sets.push_back({{1, 1e12, -0.999999, -1, 1e-6}, 1e12});
  sets.push_back({{0.9, 0.15, 0.5, -1, 0.4}, 0.0});  // intermediate phase, R/T = 0
  // eta0 = 5e-19: the rates are below the rounding of the Monte Carlo energy changes (steps 5, 6), and neighbours.
  for (const double mu : {0.5, infinity, 1e-8}) sets.push_back({{1, mu, -0.999999, -1, 1e-12}, 0.0});
  sets.push_back({{1, 0.5, -0.999999, -1, 1e-12}, 1e-9});
  sets.push_back({{0.999, 0.5, -0.999999, -1, 1e-12}, 0.0});
  sets.push_back({{1, 0.5, -0.999999, -1, 1e-6}, 1e-9});
  // Elastic, nearly perfectly rough, tiny q: the ratio relaxes on the time 1/eta0 (steps 19, 21), and neighbours.
  sets.push_back({{1, 1e12, 1, -1, 1e-6}, 0.0});
  sets.push_back({{1, infinity, 1, -1, 1e-12}, 0.0});
  sets.push_back({{1, infinity, 1, -1, 1e-6}, 0.3});
  sets.push_back({{1, 1e12, 1, -1, 1e-12}, 1e12});
  sets.push_back({{0.999, infinity, 1, -1, 1e-12}, 0.0});
  std::mt19937_64 rng(20001119);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto pick = [&](std::initializer_list<double> specials, double lo, double hi, bool log) {
    if (u(rng) < 0.3) return *(specials.begin() + std::size_t(u(rng) * double(specials.size())) % specials.size());
    const double t = u(rng);
    return log ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))) : lo + t * (hi - lo);
  };
  while (sets.size() < 200) {
    Material m = base;
    m.eps = pick({0.0, 1.0}, 0.0, 1.0, false);
    m.mu = pick({0.0, 1e-12, 1e-8, 1e12, infinity}, 1e-12, 1e12, true);
    m.beta0 = pick({-0.999999, 1.0}, -0.999999, 1.0, false);
    m.q = pick({1e-12, 1e-6, 2.0 / 3}, 1e-12, 2.0 / 3, true);
    const double ratio = pick({0.0, 1e12}, 1e-6, 1e6, true);
    sets.push_back({m, ratio});
  }
  return sets;
}

}  // namespace

TEST_CASE("derivation: no step disagrees at 200 allowed materials with the extremes, each within 2 s") {
  int not_applicable = 0, agreeing = 0;
  double slowest = 0;
  for (const auto& [m, ratio] : allowed_sets()) {
    compare::DerivationOptions o;
    o.ratio = ratio;
    INFO("eps " << m.eps << " mu " << m.mu << " beta0 " << m.beta0 << " q " << m.q << " R/T " << ratio);
    // Processor time of this (single-threaded) process: the work of one walk through, not the load of a shared
    // machine running the suite in parallel.
    const std::clock_t t0 = std::clock();
    const auto steps = compare::derivation_walkthrough(m, o);
    const double seconds = double(std::clock() - t0) / CLOCKS_PER_SEC;
    slowest = std::max(slowest, seconds);
    CHECK(seconds <= 2.0);
    CHECK(int(steps.size()) == compare::derivation_step_count());
    for (const auto& s : steps) {
      INFO("step " << s.number << " " << s.equations << ": " << s.value_a << " vs " << s.value_b << " discrepancy "
                   << s.discrepancy << " tol " << s.tolerance << " (" << s.why << ")");
      CHECK(s.status != compare::StepStatus::disagrees);
      if (s.status == compare::StepStatus::not_applicable) {
        ++not_applicable;
        CHECK(!s.why.empty());  // the reason is stated
      } else {
        ++agreeing;
        CHECK(std::isfinite(s.value_a));
        CHECK(std::isfinite(s.value_b));
      }
    }
  }
  WARN("slowest walk through " << slowest << " s (processor time); " << agreeing << " checks agree, " << not_applicable
                               << " not applicable");
  // Most checks apply: a walk through that declined everything would pass this test trivially.
  CHECK(agreeing > 4 * not_applicable);
}

// ---- A wrong formula is caught --------------------------------------------------------------------------------------

namespace {

// Eq. (18) transcribed from the paper, with the denominator of the arctan terms either as printed (cos gamma0) or
// misread as cot gamma0 (the wrong candidate).
ReducedRates transcribed_eq18(const Material& m, double alpha, bool cot_in_denominator) {
  const double cot0 = -abs_cot_gamma0(m);  // Eq. (6): negative
  const double gamma0 = std::atan2(1.0, cot0);  // in (pi/2, pi)
  const double s0 = std::sin(gamma0), c0 = std::cos(gamma0), etac = eta0(m) * s0;
  const double d = 1 + alpha * c0 * c0, sq = std::sqrt(1 + alpha);
  const double bracket = s0 / d + std::atan(sq * cot0) / (sq * (cot_in_denominator ? cot0 : c0));
  return {-((1 - m.eps * m.eps) / 4 - etac * etac * (1 + alpha) / d + etac / 2 * bracket),
          etac / (2 * m.q) * (2 * etac * (1 + alpha) / d - m.q * alpha * bracket)};
}

}  // namespace

TEST_CASE("derivation: Eq. (18) with cot instead of cos in the arctan denominator is caught") {
  for (const Material m : {Material{0.9, 0.5, 0.5, -1, 0.4}, Material{0.3, 0.2, 0.5, -1, 0.4},
                           Material{0.87, 0.25, 0.43, -1, 0.4}}) {
    const auto as_printed = compare::check_printed_eq18(
        m, 0.75, [](const Material& x, double a) { return transcribed_eq18(x, a, false); });
    const auto wrong = compare::check_printed_eq18(
        m, 0.75, [](const Material& x, double a) { return transcribed_eq18(x, a, true); });
    INFO("mu " << m.mu << ": printed " << as_printed.discrepancy << ", wrong " << wrong.discrepancy);
    CHECK(as_printed.status == compare::StepStatus::agrees);
    CHECK(wrong.status == compare::StepStatus::disagrees);
    CHECK(wrong.discrepancy > 1e-3);
  }
}

TEST_CASE("derivation: the paper's inverted basin sentence is caught, the corrected one agrees") {
  // eps 0.9, mu 0.15, beta0 0.5: intermediate (mu1 = 0.1024 < mu < mu2 = 0.2294, docs/phase.md).
  const Material m{0.9, 0.15, 0.5, -1, 0.4};
  const auto corrected = compare::check_basin(m, [](double k0, double ku) { return k0 > ku; });
  // "only if R(0)/T(0) is smaller than the greater zero ... the rotational energy survives"
  const auto as_printed = compare::check_basin(m, [](double k0, double ku) { return k0 < ku; });
  CHECK(corrected.status == compare::StepStatus::agrees);
  CHECK(corrected.value_a == 2);
  CHECK(as_printed.status == compare::StepStatus::disagrees);
  CHECK(as_printed.value_a == 0);
  // Outside the intermediate phase the sentence cannot be tested: not applicable, with the reason.
  const auto rough = compare::check_basin({0.9, 0.5, 0.5, -1, 0.4}, [](double k0, double ku) { return k0 < ku; });
  CHECK(rough.status == compare::StepStatus::not_applicable);
  CHECK(rough.why.find("rough") != std::string::npos);
}

TEST_CASE("derivation: the sliding branch is compared with Coulomb's law, not only for continuity") {
  // Just inside the sliding range, |g_n|/|g_t| = |cot gamma0| (1 - 1e-6), Coulomb's law gives
  // eta = (1+eps)/2 mu |g_n|/|g_t| = eta0 (1 - 1e-6) (Eq. (6)); computed here from the material alone.
  for (const Material m : {Material{0.9, 0.5, 0.5, -1, 0.4}, Material{0.3, 0.2, -0.4, -1, 0.25},
                           Material{1.0, 1e-8, 1.0, -1, 2.0 / 3}}) {
    const auto s = compare::derivation_step(m, 4);
    const double e0 = m.q * (1 + m.beta0) / (2 * (1 + m.q));
    REQUIRE(s.status == compare::StepStatus::agrees);
    CHECK(s.value_b == Approx(e0 * (1 - 1e-6)).epsilon(1e-14));
    CHECK(s.value_a == Approx(e0 * (1 - 1e-6)).epsilon(1e-12));
    // A sliding branch off by a factor 2 would be off by 1 relative: far outside the tolerance.
    CHECK(std::abs(2 * s.value_a - s.value_b) / s.value_b > 1e6 * s.tolerance);
  }
}

TEST_CASE("derivation: a step that does not apply says why, and --step numbers are checked") {
  const auto at_inf = compare::derivation_step({0.9, infinity, 0.5, -1, 0.4}, 4);
  CHECK(at_inf.status == compare::StepStatus::not_applicable);
  CHECK(at_inf.why.find("mu = inf") != std::string::npos);
  CHECK(compare::derivation_step({0.9, 0.5, 0.5, -1, 0.4}, 4).status == compare::StepStatus::agrees);
  CHECK_THROWS_AS(compare::derivation_step({0.9, 0.5, 0.5, -1, 0.4}, 0), InvalidParameter);
  CHECK_THROWS_AS(compare::derivation_step({0.9, 0.5, 0.5, -1, 0.4}, compare::derivation_step_count() + 1),
                  InvalidParameter);
}
