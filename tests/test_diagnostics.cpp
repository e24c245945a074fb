// Gaussian-breakdown diagnostics against exact properties of Maxwellian and log-normal samples.
#include "roughcool/compare/diagnostics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/random.hpp"

using namespace roughcool;
using namespace roughcool::compare;

namespace {

std::vector<double> gaussian_vectors(std::size_t n, double sigma, std::uint64_t seed) {
  RandomStream r(seed, 0);
  std::vector<double> x(3 * n);
  for (auto& v : x) v = sigma * r.normal() + 0.3;  // an offset: diagnostics are about the mean
  return x;
}

// |u| log-normal with parameters (m, s), direction isotropic.
std::vector<double> lognormal_vectors(std::size_t n, double m, double s, std::uint64_t seed) {
  RandomStream r(seed, 1);
  std::vector<double> x(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    double d[3] = {r.normal(), r.normal(), r.normal()};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double mag = std::exp(m + s * r.normal());
    for (int k = 0; k < 3; ++k) x[3 * i + k] = mag * d[k] / len;
  }
  return x;
}

}  // namespace

TEST_CASE("diagnostics: a Maxwellian sample has kurtosis 3, <u^4>/<u^2>^2 = 5/3 and a small KS distance") {
  const std::size_t n = 200000;
  const auto d = vector_diagnostics(gaussian_vectors(n, 2.0, 11));
  // standard errors: kurtosis of a normal sample ~ sqrt(24/n) per component (3 components averaged)
  CHECK(d.kurtosis_component == Approx(3.0).margin(5 * std::sqrt(24.0 / (3.0 * n))));
  // <r^4>/<r^2>^2 = 15 s^4 / (9 s^4) = 5/3; its sampling error is ~ sqrt(Var(r^4)/n)/<r^2>^2 ~ 3.5/sqrt(n)
  CHECK(d.kurtosis_norm == Approx(5.0 / 3.0).margin(5 * 3.5 / std::sqrt(double(n))));
  CHECK(d.mean_square == Approx(12.0).epsilon(0.01));
  // Kolmogorov: sqrt(n) D is below 1.95 with probability 0.999
  CHECK(d.ks_maxwell * std::sqrt(double(n)) < 1.95);
  CHECK(d.ks_lognormal > 0.02);  // a Maxwellian is not log-normal
  CHECK(d.top1_energy_fraction == Approx(d.top1_energy_fraction_maxwell).epsilon(0.05));
}

TEST_CASE("diagnostics: a log-normal |u| is recognised and its parameters recovered") {
  const std::size_t n = 100000;
  const double m = -1.0, s = 1.5;
  const auto d = vector_diagnostics(lognormal_vectors(n, m, s, 5));
  // the mean subtraction shifts |u| a little (mean of the sample ~ 1/sqrt(n))
  CHECK(d.lognormal_mu == Approx(m).margin(0.02));
  CHECK(d.lognormal_sigma == Approx(s).margin(0.02));
  CHECK(d.ks_lognormal * std::sqrt(double(n)) < 1.95 * 2);
  CHECK(d.ks_maxwell > 0.1);
  CHECK(d.kurtosis_component > 10.0);  // heavy tails: few fast particles carry the energy
  CHECK(d.top1_energy_fraction > 5 * d.top1_energy_fraction_maxwell);
}

TEST_CASE("diagnostics: the Maxwell top-energy share from the incomplete gamma function") {
  // Independent route: numerical integration of r^4 exp(-r^2/2) above the quantile (sigma = 1).
  const double top = 0.01;
  // quantile of |u| by bisection on the CDF
  double lo = 0, hi = 10;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (maxwell_cdf(mid, 3.0) < 1 - top ? lo : hi) = mid;
  }
  double num = 0, den = 0;
  const int steps = 200000;
  const double h = 20.0 / steps;
  for (int i = 0; i < steps; ++i) {
    const double r = (i + 0.5) * h, w = std::pow(r, 4) * std::exp(-0.5 * r * r) * h;
    den += w;
    if (r > lo) num += w;
  }
  CHECK(maxwell_top_energy_fraction(top) == Approx(num / den).epsilon(1e-4));
  CHECK_THROWS_AS(maxwell_top_energy_fraction(1.5), InvalidParameter);
}

TEST_CASE("diagnostics: the ln|u| histogram is a density and matches the Maxwellian one") {
  const auto x = gaussian_vectors(400000, 1.0, 3);
  const auto h = log_abs_histogram(x, 30);
  double total = 0, l1 = 0;
  for (std::size_t b = 0; b < h.centre.size(); ++b) {
    total += h.density[b] * h.bin_width;
    l1 += std::abs(h.density[b] - h.maxwell[b]) * h.bin_width;
  }
  CHECK(total == Approx(1.0).epsilon(1e-12));
  CHECK(l1 < 0.02);  // binning (curvature over a bin of ~0.4) and sampling noise
  CHECK_THROWS_AS(log_abs_histogram(x, 0), InvalidParameter);
  CHECK_THROWS_AS(vector_diagnostics(std::vector<double>{1, 2, 3}), InvalidParameter);
}
