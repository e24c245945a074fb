// The statistics behind the verdicts of roughcool paper: mean, standard error, median and the spread of the
// median, against values worked out by hand; and the sigma count.
#include <catch2/catch.hpp>

#include <cmath>
#include <fmt/format.h>

#include <limits>
#include <string>
#include <utility>

#include "roughcool/compare/paper_figures.hpp"

using namespace roughcool::compare::detail;

TEST_CASE("spread of per-replica values: mean, standard error, median, median spread") {
  // 1, 2, 3, 4, 100: mean 22, sample sd = sqrt(((21^2 + 20^2 + 19^2 + 18^2) + 78^2) / 4) = sqrt(7610/4)
  const Spread s = spread({1, 2, 3, 4, 100});
  CHECK(s.n == 5);
  CHECK(s.mean == Approx(22.0));
  CHECK(s.se == Approx(std::sqrt(7610.0 / 4.0) / std::sqrt(5.0)));
  CHECK(s.median == Approx(3.0));
  // |x - 3| = 2, 1, 0, 1, 97: MAD = 1, so one replica far out does not set the spread of the median.
  CHECK(s.median_se == Approx(1.2533 * 1.4826 / std::sqrt(5.0)));
}

TEST_CASE("spread of an even number of values and of non-finite ones") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Spread s = spread({4, 1, nan, 3, 2});
  CHECK(s.n == 4);
  CHECK(s.median == Approx(2.5));
  CHECK(s.median_se == Approx(1.2533 * 1.4826 * 1.0 / 2.0));  // |x - 2.5| = 1.5, 0.5, 0.5, 1.5: MAD 1
  const Spread one = spread({7});
  CHECK(one.mean == 7);
  CHECK(std::isnan(one.se));  // no spread from one replica
  CHECK(spread({}).n == 0);
}

TEST_CASE("the estimate of a tail-dominated ratio is one statistic: its value, spread, text and sigma all from ln x") {
  // 1, 10, 100, 1000: ln x = 0, L, 2L, 3L with L = ln 10. Median of ln x = 1.5 L, so the value is 10^1.5 = 31.62
  // (the median of x itself would be 55); |ln x - 1.5 L| = 1.5L, 0.5L, 0.5L, 1.5L: MAD = L, spread of the median
  // 1.2533 * 1.4826 * L / 2, the factor exp of it.
  const double L = std::log(10.0), s_ln = 1.2533 * 1.4826 * L / 2.0;
  const Estimate e = estimate({1, 10, 100, 1000}, true);
  CHECK(e.log);
  CHECK(e.n == 4);
  CHECK(e.value == Approx(std::pow(10.0, 1.5)));
  CHECK(e.spread == Approx(std::exp(s_ln)));
  // The sigma is counted in ln x with the spread of ln x, and the text shows the factor, not a linear ±.
  CHECK(e.sigmas_from(1.0) == Approx(1.5 * L / s_ln));
  CHECK(e.text() == fmt::format("31.62 ×/÷ {:.3g}", std::exp(s_ln)));
  CHECK(e.text().find("±") == std::string::npos);
  CHECK_THAT(e.statistic(), Catch::Matchers::Contains("geometric median"));
  // Two estimates of ln: their ln differ by ln 10 over hypot of the two ln spreads.
  const Estimate f = estimate({10, 100, 1000, 10000}, true);
  CHECK(e.sigmas_from(f) == Approx(L / std::hypot(s_ln, s_ln)));
  // Non-positive values have no ln: dropped.
  CHECK(estimate({-1, 0, 10}, true).n == 1);
}

TEST_CASE("the estimate of a mean: mean ± standard error") {
  const Estimate e = estimate({1.0, 1.2}, false);
  CHECK_FALSE(e.log);
  CHECK(e.value == Approx(1.1));
  CHECK(e.spread == Approx(0.1));  // sd 0.1414 / sqrt(2)
  CHECK(e.sigmas_from(1.0) == Approx(1.0));
  CHECK(e.text() == "1.1 ± 0.1");
  CHECK_THROWS(e.sigmas_from(estimate({1, 2}, true)));
}

TEST_CASE("sigmas: deviation over standard error") {
  CHECK(sigmas(1.1, 1.0, 0.05) == Approx(2.0));
  CHECK(sigmas(0.9, 1.0, 0.05) == Approx(2.0));
  CHECK(sigmas(1.0, 1.0, 0.0) == 0.0);
  CHECK(std::isinf(sigmas(1.2, 1.0, 0.0)));
}

TEST_CASE("every scene of the run is accepted by the engines, at the packing fraction of the reading asked for") {
  for (bool quick : {true, false}) {
    for (auto [density, phi] : {std::pair{roughcool::sim::PaperDensity::diameter, 0.101 / 8},
                                std::pair{roughcool::sim::PaperDensity::radius, 0.101}}) {
      const auto scenes = paper_scenes(quick, 2, 1, density);
      CHECK(scenes.size() == 7);  // Figs. 2, 3, 8 and four floors of Fig. 10
      for (const auto& s : scenes) {
        CHECK_NOTHROW(validate(s));
        CHECK(s.phi == phi);
        CHECK(s.snapshot_tau.back() == s.tau_max);
      }
    }
  }
}

TEST_CASE("the paper's printed transition values come from docs/paper-printed-values.csv, as the paper prints them") {
  // Herbst, Huthmann & Zippelius, Granular Matter 2 (2000) 211: captions of Figs. 5, 7 and 8.
  CHECK(paper_printed_values().size() == 5);
  CHECK(paper_printed(5, "mu1").value == 0.10237);
  CHECK(paper_printed(5, "mu2").value == 0.22942);
  CHECK(paper_printed(8, "mu1").value == 0.14349);
  CHECK(paper_printed(8, "mu2").value == 0.26366);
  CHECK(paper_printed(7, "mu1").value == 0.12340);
  CHECK(std::string(paper_printed(7, "mu1").text) == "0.12340");  // the digits as printed, the trailing zero too
  CHECK(paper_printed(8, "mu1").eps == 0.87);
  CHECK(paper_printed(8, "mu1").beta0 == 0.43);
  CHECK(paper_printed(7, "mu1").beta0 == -0.99);
  CHECK_THAT(paper_printed(5, "mu2").where, Catch::Matchers::Contains("caption of Fig. 5"));
  CHECK(find_paper_printed(7, "mu2") == nullptr);  // the Fig. 7 caption prints no mu2
  CHECK_THROWS(paper_printed(4, "mu1"));
}

TEST_CASE("the verdict rule: agrees within 3 standard errors, differs beyond Student's t critical value, undetermined between") {
  using roughcool::compare::paper_differs_critical;
  using roughcool::compare::paper_differs_probability;
  using roughcool::compare::paper_verdict;
  // The level: a normal deviation beyond 3 sigma, both sides: 0.0026998.
  CHECK(paper_differs_probability() == Approx(0.0026997960632601866).epsilon(1e-12));
  const double a = 1.0 - 0.5 * paper_differs_probability();
  // One degree of freedom (2 replicas): Student's t is the Cauchy law, quantile tan(pi (a - 1/2)) = 235.8.
  CHECK(paper_differs_critical(1) == Approx(std::tan(M_PI * (a - 0.5))).epsilon(1e-10));
  CHECK(paper_differs_critical(1) == Approx(235.78).epsilon(1e-4));
  // Two: F(t) = 1/2 + t / (2 sqrt(2 + t^2)), so t = u sqrt(2 / (1 - u^2)) with u = 2a - 1.
  const double u = 2 * a - 1;
  CHECK(paper_differs_critical(2) == Approx(u * std::sqrt(2 / (1 - u * u))).epsilon(1e-10));
  // Many: the normal 3 sigma.
  CHECK(paper_differs_critical(1e7) == Approx(3.0).epsilon(1e-5));
  CHECK(paper_differs_critical(std::numeric_limits<double>::infinity()) == 3.0);
  CHECK(std::isinf(paper_differs_critical(0)));
  CHECK(paper_differs_critical(7) > 4.5);  // 8 replicas: still well above 3
  // The quick mode's 2 replicas: 4.1 standard errors (Fig. 2 in the quick run) is undetermined, not a difference.
  CHECK(std::string(paper_verdict(4.1, 1)) == "undetermined");
  CHECK(std::string(paper_verdict(4.1, 1000)) == "differs");
  CHECK(std::string(paper_verdict(240, 1)) == "differs");
  CHECK(std::string(paper_verdict(2.9, 1)) == "agrees");
  CHECK(std::string(paper_verdict(3.0, 1)) == "agrees");
  CHECK(std::string(paper_verdict(std::numeric_limits<double>::quiet_NaN(), 7)) == "undetermined");
  CHECK(std::string(paper_verdict(std::numeric_limits<double>::infinity(), 7)) == "differs");
}

TEST_CASE("Welch-Satterthwaite degrees of freedom of MD against DSMC") {
  // Equal spreads and replicas: 2 (n - 1).
  const Estimate a = estimate({1.0, 1.2, 1.1, 0.9}, false);
  CHECK(welch_dof(a, a) == Approx(6.0));
  CHECK(a.dof() == 3.0);
  CHECK(a.standard_error() == Approx(a.spread));
  // One spread far larger: its own n - 1.
  const Estimate b = estimate({1.0, 1.0000001, 0.9999999, 1.0, 1.0, 1.0, 1.0, 1.0}, false);
  const Estimate c = estimate({1.0, 2.0}, false);
  CHECK(welch_dof(c, b) == Approx(1.0).epsilon(1e-6));
  // An estimate of ln counts its spread in ln.
  const Estimate l = estimate({1, 10, 100, 1000}, true);
  CHECK(l.standard_error() == Approx(std::log(l.spread)));
  CHECK(welch_dof(l, l) == Approx(6.0));
  // One replica: no spread, no degrees of freedom.
  CHECK(welch_dof(estimate({1.0}, false), a) == 0.0);
}

TEST_CASE("MD against DSMC: no more degrees of freedom than the side with fewer replicas") {
  // Two MD replicas with a small spread against four DSMC replicas: Welch-Satterthwaite gives 2.5 degrees of
  // freedom, trusting the one degree of freedom of MD's standard error (worked out by hand).
  const Estimate md = estimate({1.040, 1.042}, false);
  const Estimate ds = estimate({1.000, 1.002, 0.998, 1.001}, false);
  CHECK(welch_dof(md, ds) == Approx(2.54).epsilon(1e-2));
  CHECK(md_vs_dsmc_dof(md, ds) == Approx(1.0));
  const double z = md.sigmas_from(ds);
  CHECK(z == Approx(31.0).epsilon(1e-2));
  CHECK(z > roughcool::compare::paper_differs_critical(welch_dof(md, ds)));  // Welch alone: differs
  // With one degree of freedom a difference needs Student's t critical value (235.8 sigma): undetermined.
  CHECK(std::string(roughcool::compare::paper_verdict(z, md_vs_dsmc_dof(md, ds))) == "undetermined");
  // Many replicas on both sides: Welch-Satterthwaite's value stands where it is the smaller.
  const Estimate a = estimate({1.0, 1.2, 1.1, 0.9, 1.05, 0.95, 1.1, 0.9}, false);
  const Estimate b = estimate({1.0, 1.0001, 0.9999, 1.0, 1.0, 1.0, 1.0, 1.0}, false);
  CHECK(md_vs_dsmc_dof(a, b) == Approx(welch_dof(a, b)));
  CHECK(md_vs_dsmc_dof(a, b) <= 7.0);
}

TEST_CASE("collision rate over Enskog's from a run's rows") {
  // Haff's law T = (1 + tau/t0)^-2 at the Enskog rate: the collisions per particle are the exact integral
  // (3/4) t0 ln(1 + tau/t0) of (3/4) sqrt(T), so the ratio is 1 up to the quadrature of the grid.
  const double t0 = 3.0;
  std::vector<roughcool::sim::Row> rows{{0.0, 1.0, 0.0, 0.0}};
  for (int k = -20; k <= 40; ++k) {
    const double tau = std::pow(10.0, k / 10.0);
    rows.push_back({tau, std::pow(1.0 + tau / t0, -2.0), 0.0, 0.75 * t0 * std::log1p(tau / t0)});
  }
  CHECK(enskog_rate_ratio(rows) == Approx(1.0).epsilon(2e-3));
  // A gas that collides 2 % less often than Enskog's rate of its temperature.
  auto slow = rows;
  for (auto& r : slow) r.collisions_per_particle *= 0.98;
  CHECK(enskog_rate_ratio(slow) == Approx(0.98).epsilon(2e-3));
  CHECK(std::isnan(enskog_rate_ratio({rows.front()})));
}
