#pragma once
// Gaussian-breakdown diagnostics of a snapshot of angular (or translational) velocities: the HCS theory assumes
// Maxwellians (Eq. 15); these numbers say how far a simulated gas is from that (paper Sec. 3.3, Figs. 8-9).
#include <span>
#include <vector>

namespace roughcool::compare {

/// Moments and fits of a sample of 3-vectors u_i (angular velocities or velocities), taken about their mean.
struct VectorDiagnostics {
  std::size_t n = 0;
  double mean_square = 0;          ///< <|u|^2> (= 3 T / inertia for a Maxwellian)
  double kurtosis_component = 0;   ///< <u_x^4> / <u_x^2>^2 averaged over x, y, z; Gaussian: 3
  double kurtosis_norm = 0;        ///< <|u|^4> / <|u|^2>^2; Maxwellian: 5/3
  double a2 = 0;                   ///< Sonine coefficient 3/5 <|u|^4>/<|u|^2>^2 - 1; Maxwellian: 0
  double lognormal_mu = 0;         ///< maximum-likelihood log-normal fit of |u|: mean of ln|u|
  double lognormal_sigma = 0;      ///< ... and its standard deviation
  double ks_maxwell = 0;           ///< Kolmogorov-Smirnov distance of |u| from the Maxwell law with the same <|u|^2>
  double ks_lognormal = 0;         ///< ... from the fitted log-normal
  double top1_energy_fraction = 0; ///< share of sum |u|^2 held by the 1 % largest |u|
  double top1_energy_fraction_maxwell = 0;  ///< the same for a Maxwellian (analytic), for reference
};

/// Diagnostics of n 3-vectors stored as xyz triples (size 3n, n >= 2).
VectorDiagnostics vector_diagnostics(std::span<const double> xyz);

/// Histogram of ln|u| (about the mean) as a probability density, with the Maxwellian density of ln|u| at the
/// same <|u|^2> and the fitted log-normal (a Gaussian in ln|u|) at the bin centres (Fig. 9).
struct LogHistogram {
  std::vector<double> centre, density, maxwell, lognormal;
  double bin_width = 0;
};
LogHistogram log_abs_histogram(std::span<const double> xyz, int bins);

/// Maxwell (chi with 3 degrees of freedom) CDF of r for <|u|^2> = mean_square.
double maxwell_cdf(double r, double mean_square);
/// Share of <|u|^2> carried by the fraction `top` of largest |u| in a Maxwellian: 1 - P(5/2, x) at the
/// (1 - top) quantile x of P(3/2, .) - exact, from the regularised incomplete gamma function.
double maxwell_top_energy_fraction(double top);

}  // namespace roughcool::compare
