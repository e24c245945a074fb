#pragma once
// arctan(y)/y and relatives, accurate at y -> 0 (mu -> inf) where the direct formulas are 0/0 or cancel.
#include <cmath>
#include <functional>

namespace roughcool::detail {

/// arctan(y)/y for y >= 0; series below 1e-4 (next term y^6/7 < 1e-24).
inline double atan_over_y(double y) {
  if (y < 1e-4) {
    const double y2 = y * y;
    return 1.0 - y2 * (1.0 / 3.0 - y2 / 5.0);
  }
  if (std::isinf(y)) return 0.0;
  return std::atan(y) / y;
}

/// Sum_{n>=0} (-1)^n s^n / (2n + 2j + 1) ... helper: 28 terms suffice for y^2 <= 1/4 (0.25^28 < 1e-16).
inline double alt_series(double y2, int j) {
  double s = 0;
  for (int n = 27; n >= 0; --n) s = 1.0 / (2 * n + 2 * j + 1) - y2 * s;
  return s;
}

/// d/dy [arctan(y)/y] = (y/(1+y^2) - arctan y)/y^2; the difference cancels like y^3, so series for y < 1/2:
/// sum_{n>=1} (-1)^n 2n y^(2n-1)/(2n+1).
inline double d_atan_over_y(double y) {
  if (y < 0.5) {
    const double y2 = y * y;
    double s = 0;
    for (int n = 28; n >= 1; --n) s = 2.0 * n / (2 * n + 1) - y2 * s;  // s = sum (-1)^(n-1) 2n/(2n+1) y^(2n-2)
    return -y * s;
  }
  if (std::isinf(y)) return 0.0;
  return (y / (1.0 + y * y) - std::atan(y)) / (y * y);
}

/// (1 - arctan(y)/y) / y^2 = sum_{n>=1} (-1)^(n+1) y^(2n-2)/(2n+1), series for y < 1/2.
inline double one_minus_atan_over_y_over_y2(double y) {
  if (y < 0.5) return alt_series(y * y, 1);
  if (std::isinf(y)) return 0.0;
  return (1.0 - std::atan(y) / y) / (y * y);
}

/// A root of fn on [a, b] (0 < a < b, sign change), geometric bisection then TOMS 748 to ~1 ulp.
double root_in_alpha(const std::function<double(double)>& fn, double a, double b);

}  // namespace roughcool::detail
