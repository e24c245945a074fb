#include "roughcool/compare/diagnostics.hpp"

#include <algorithm>
#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <numbers>

#include "roughcool/theory/error.hpp"

namespace roughcool::compare {

namespace {

std::vector<double> centred_norms(std::span<const double> xyz, double mean[3]) {
  if (xyz.size() % 3 != 0 || xyz.size() < 6) throw InvalidParameter("sample size", "3n values with n >= 2", double(xyz.size()));
  const std::size_t n = xyz.size() / 3;
  mean[0] = mean[1] = mean[2] = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) mean[d] += xyz[3 * i + d];
  for (int d = 0; d < 3; ++d) mean[d] /= double(n);
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0;
    for (int d = 0; d < 3; ++d) s += (xyz[3 * i + d] - mean[d]) * (xyz[3 * i + d] - mean[d]);
    r[i] = std::sqrt(s);
  }
  return r;
}

}  // namespace

double maxwell_cdf(double r, double mean_square) {
  // |u|^2 / (2 sigma^2) is Gamma(3/2) distributed, sigma^2 = <|u|^2>/3.
  if (r <= 0) return 0.0;
  return boost::math::gamma_p(1.5, 1.5 * r * r / mean_square);
}

double maxwell_top_energy_fraction(double top) {
  if (!(top > 0 && top < 1)) throw InvalidParameter("top", "(0, 1)", top);
  const double x = boost::math::gamma_p_inv(1.5, 1.0 - top);  // quantile of |u|^2/(2 sigma^2)
  return boost::math::gamma_q(2.5, x);                          // |u|^2-weighted tail: shape 3/2 + 1
}

VectorDiagnostics vector_diagnostics(std::span<const double> xyz) {
  double mean[3];
  std::vector<double> r = centred_norms(xyz, mean);
  const std::size_t n = r.size();
  VectorDiagnostics d;
  d.n = n;
  double m2c[3] = {0, 0, 0}, m4c[3] = {0, 0, 0}, m2 = 0, m4 = 0, lsum = 0, lsq = 0;
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double u = xyz[3 * i + k] - mean[k];
      m2c[k] += u * u;
      m4c[k] += u * u * u * u;
    }
    const double s = r[i] * r[i];
    m2 += s;
    m4 += s * s;
    if (r[i] > 0) {
      const double l = std::log(r[i]);
      lsum += l;
      lsq += l * l;
      ++nonzero;
    }
  }
  m2 /= double(n);
  m4 /= double(n);
  double kc = 0;
  for (int k = 0; k < 3; ++k) kc += (m4c[k] / double(n)) / ((m2c[k] / double(n)) * (m2c[k] / double(n)));
  d.mean_square = m2;
  d.kurtosis_component = kc / 3.0;
  d.kurtosis_norm = m4 / (m2 * m2);
  d.a2 = 0.6 * d.kurtosis_norm - 1.0;
  if (nonzero >= 2) {
    d.lognormal_mu = lsum / double(nonzero);
    d.lognormal_sigma = std::sqrt(std::max(0.0, lsq / double(nonzero) - d.lognormal_mu * d.lognormal_mu));
  }
  std::sort(r.begin(), r.end());
  double ks_m = 0, ks_l = 0;
  const bool lognormal_ok = d.lognormal_sigma > 0;
  const boost::math::lognormal_distribution<double> ln(d.lognormal_mu, lognormal_ok ? d.lognormal_sigma : 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double lo = double(i) / double(n), hi = double(i + 1) / double(n);
    const double Fm = maxwell_cdf(r[i], m2);
    ks_m = std::max({ks_m, std::abs(Fm - lo), std::abs(Fm - hi)});
    if (lognormal_ok && r[i] > 0) {
      const double Fl = boost::math::cdf(ln, r[i]);
      ks_l = std::max({ks_l, std::abs(Fl - lo), std::abs(Fl - hi)});
    }
  }
  d.ks_maxwell = ks_m;
  d.ks_lognormal = lognormal_ok ? ks_l : 1.0;
  // top 1 %: at least one particle
  const std::size_t k = std::max<std::size_t>(1, n / 100);
  double top = 0, all = 0;
  for (std::size_t i = 0; i < n; ++i) {
    all += r[i] * r[i];
    if (i >= n - k) top += r[i] * r[i];
  }
  d.top1_energy_fraction = all > 0 ? top / all : 0.0;
  d.top1_energy_fraction_maxwell = maxwell_top_energy_fraction(double(k) / double(n));
  return d;
}

LogHistogram log_abs_histogram(std::span<const double> xyz, int bins) {
  if (bins < 1) throw InvalidParameter("bins", "an integer >= 1", bins);
  double mean[3];
  const std::vector<double> r = centred_norms(xyz, mean);
  const auto d = vector_diagnostics(xyz);
  std::vector<double> l;
  for (double x : r)
    if (x > 0) l.push_back(std::log(x));
  LogHistogram h;
  if (l.empty()) return h;
  const auto [mn, mx] = std::minmax_element(l.begin(), l.end());
  const double lo = *mn, hi = *mx > *mn ? *mx : *mn + 1.0;
  h.bin_width = (hi - lo) / bins;
  std::vector<double> count(bins, 0.0);
  for (double x : l) count[std::min(bins - 1, int((x - lo) / h.bin_width))] += 1.0;
  const double sigma2 = d.mean_square / 3.0;
  for (int b = 0; b < bins; ++b) {
    const double c = lo + (b + 0.5) * h.bin_width, u = std::exp(c);
    h.centre.push_back(c);
    h.density.push_back(count[b] / (double(r.size()) * h.bin_width));
    // density of ln r for a Maxwellian: p_r(r) r, p_r = sqrt(2/pi) r^2 / sigma^3 exp(-r^2 / (2 sigma^2))
    h.maxwell.push_back(std::sqrt(2.0 / std::numbers::pi) * u * u * u / (sigma2 * std::sqrt(sigma2)) *
                        std::exp(-u * u / (2 * sigma2)));
    const double z = d.lognormal_sigma > 0 ? (c - d.lognormal_mu) / d.lognormal_sigma : 0.0;
    h.lognormal.push_back(d.lognormal_sigma > 0
                              ? std::exp(-0.5 * z * z) / (std::sqrt(2 * std::numbers::pi) * d.lognormal_sigma)
                              : 0.0);
  }
  return h;
}

}  // namespace roughcool::compare
