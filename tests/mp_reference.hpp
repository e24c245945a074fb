#pragma once
// Independent reference for the tests: Eq. (23) exactly as printed in the paper, with cot(gamma0) < 0 from
// Eq. (6), evaluated in 50-digit arithmetic (Boost.Multiprecision). It shares no code with the library.
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>

namespace mpref {

using mp = boost::multiprecision::cpp_bin_float_50;

struct Params {
  double eps, mu, beta0, q = 0.4;  // mu may be +inf
};

inline mp eta0(const Params& p) { return mp(p.q) * (1 + mp(p.beta0)) / (2 * (1 + mp(p.q))); }

/// cot(gamma0) of Eq. (6): -2 eta0 / ((1 + eps) mu); 0 for mu = inf.
inline mp cot_gamma0(const Params& p) {
  if (std::isinf(p.mu)) return mp(0);
  return -2 * eta0(p) / ((1 + mp(p.eps)) * mp(p.mu));
}

/// Eq. (23) at x (x > 1), as printed.
inline mp f(const Params& p, const mp& x) {
  const mp e = eta0(p), q = p.q, eps = p.eps, ct = cot_gamma0(p);
  const mp z = x * ct;
  const mp at = (z == 0) ? mp(1) : mp(atan(z) / z);
  return 2 * e * e * x * x / (1 + z * z) * (1 - 1 / (q * q * (x * x - 1))) +
         e * (1 - q) / q * (1 / (1 + z * z) + at) - (1 - eps * eps) / 2;
}

/// f as a function of alpha = x^2 - 1 (alpha exact in mp from a double).
inline mp f_alpha(const Params& p, const mp& alpha) { return f(p, sqrt(1 + alpha)); }

/// d/dalpha by a central difference with relative step 1e-20: truncation ~1e-40, rounding ~1e-30 (relative).
inline mp df_dalpha(const Params& p, const mp& alpha) {
  const mp h = alpha * mp("1e-20");
  return (f_alpha(p, alpha + h) - f_alpha(p, alpha - h)) / (2 * h);
}

inline double to_d(const mp& v) { return v.convert_to<double>(); }

}  // namespace mpref
