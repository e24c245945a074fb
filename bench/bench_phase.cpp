// Phase-boundary benchmark and the hard-case table of docs/bench/phase.md.
//   bench_phase          timings (medians): mu1 per point, 200-point phase line, against bisection on max f
//   bench_phase --hard   hard cases: ours, two naive methods, and a 50-digit independent fold solve
#include <algorithm>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/phase_boundary.hpp"

using namespace roughcool;
using Clock = std::chrono::steady_clock;

namespace {

AsymptoticFunction F_of(double eps, double beta0, double mu) {
  Material m;
  m.eps = eps;
  m.beta0 = beta0;
  m.mu = mu;
  return AsymptoticFunction(m);
}

// ---- Naive method 1: count sign changes of f on a bounded, uniform grid in x (1, x_max]; mu1 by bisection on
// "at least two sign changes".
int grid_sign_changes(double eps, double beta0, double mu, double x_max, int n) {
  const auto F = F_of(eps, beta0, mu);
  int ch = 0;
  double prev = F.f(1.0 + (x_max - 1.0) / n);
  for (int i = 2; i <= n; ++i) {
    const double cur = F.f(1.0 + (x_max - 1.0) * i / n);
    if ((cur > 0) != (prev > 0)) ++ch;
    prev = cur;
  }
  return ch;
}
double naive_grid_mu1(double eps, double beta0, double x_max, int n, double rel) {
  double lo = 0, hi = mu2(eps);
  while (hi - lo > rel * hi) {
    const double m = 0.5 * (lo + hi);
    (grid_sign_changes(eps, beta0, m, x_max, n) >= 2 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

// ---- Naive method 2: bisection in mu on the sign of max f over bounded x in (1, x_max]: coarse log grid, then
// golden section around the best cell.
double max_f_bounded(double eps, double beta0, double mu, double x_max) {
  const auto F = F_of(eps, beta0, mu);
  const int n = 64;
  const double l0 = std::log(1e-8), l1 = std::log(x_max - 1.0);
  auto val = [&](double l) { return F.f(1.0 + std::exp(l)); };
  int best = 0;
  double bv = -INFINITY;
  for (int i = 0; i <= n; ++i) {
    const double v = val(l0 + (l1 - l0) * i / n);
    if (v > bv) bv = v, best = i;
  }
  double a = l0 + (l1 - l0) * std::max(0, best - 1) / n, b = l0 + (l1 - l0) * std::min(n, best + 1) / n;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a), fc = val(c), fd = val(d);
  for (int it = 0; it < 60; ++it) {
    if (fc > fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = val(c);
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = val(d);
  }
  return std::max({bv, fc, fd});
}
double naive_maxf_mu1(double eps, double beta0, double x_max, double rel) {
  double lo = 0, hi = mu2(eps);
  if (max_f_bounded(eps, beta0, hi * (1 - 1e-12), x_max) <= 0) return hi;
  while (hi - lo > rel * hi) {
    const double m = 0.5 * (lo + hi);
    (max_f_bounded(eps, beta0, m, x_max) > 0 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

// ---- The alternative at the same accuracy and without the bounded-x error: bisection in mu on the sign of
// f at the global maximum of F (the library's inner solve), to 1e-12 relative.
double bisection_global_mu1(double eps, double beta0, double rel) {
  const double m2 = mu2(eps);
  double lo = 0, hi = m2;
  while (hi - lo > rel * hi) {
    const double m = 0.5 * (lo + hi);
    (detail::f_at_maximum(eps, beta0, 0.4, m) > 0 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

// ---- 50-digit independent fold solve (same construction as tests/test_phase_boundary.cpp).
using mp = boost::multiprecision::cpp_bin_float_50;
mp f_mp(double eps, double beta0, const mp& mu, const mp& alpha) {
  const mp q = 0.4, e = q * (1 + mp(beta0)) / (2 * (1 + q)), ct = -2 * e / ((1 + mp(eps)) * mu);
  const mp x = sqrt(1 + alpha), z = x * ct;
  return 2 * e * e * x * x / (1 + z * z) * (1 - 1 / (q * q * alpha)) + e * (1 - q) / q * (1 / (1 + z * z) + atan(z) / z) -
         (1 - mp(eps) * mp(eps)) / 2;
}
mp g_mp(double eps, double beta0, const mp& mu, const mp& alpha) {
  const mp h = alpha * mp("1e-20");
  return alpha * (f_mp(eps, beta0, mu, alpha + h) - f_mp(eps, beta0, mu, alpha - h)) / (2 * h);
}
double mp_mu1(double eps, double beta0, double mu0, double alpha0) {
  mp mu = mu0, u = log(mp(alpha0));
  for (int it = 0; it < 60; ++it) {
    const mp al = exp(u), r1 = f_mp(eps, beta0, mu, al), r2 = g_mp(eps, beta0, mu, al);
    const mp hu("1e-15"), hm = mu * mp("1e-15");
    const mp a11 = (f_mp(eps, beta0, mu, exp(u + hu)) - r1) / hu, a12 = (f_mp(eps, beta0, mu + hm, al) - r1) / hm;
    const mp a21 = (g_mp(eps, beta0, mu, exp(u + hu)) - r2) / hu, a22 = (g_mp(eps, beta0, mu + hm, al) - r2) / hm;
    const mp det = a11 * a22 - a12 * a21;
    const mp du = -(r1 * a22 - r2 * a12) / det, dm = -(a11 * r2 - a21 * r1) / det;
    u += du;
    mu += dm;
    if (abs(dm) < mp("1e-35") * mu) break;
  }
  return mu.convert_to<double>();
}

template <class Fn>
double median_us(Fn&& fn, int reps) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

volatile double sink = 0;

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--hard") == 0) {
    struct C {
      double eps, beta0;
      const char* why;
    };
    const C cases[] = {
        {0.9, 0.5, "paper Fig. 5"},
        {0.97, -0.99, "paper Fig. 7, fold at large x"},
        {0.5, -0.9, "beta0 -> -1"},
        {0.9, -0.999999, "beta0 -> -1, mu1 ~ mu2"},
        {0.3, -0.9999, "beta0 -> -1, eps small"},
        {0.999999, 0.5, "eps -> 1, mu tiny"},
        {0.99, 1.0, "beta0 = 1, eps -> 1"},
        {1e-9, 0.5, "eps -> 0"},
    };
    std::printf("| eps | beta0 | case | x_fold | ours mu1 | 50-digit mu1 | rel. diff | grid x<=100 (1000 pts) | max f, x<=100 | mu2 |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& c : cases) {
      const FoldPoint p = mu1_fold(c.eps, c.beta0);
      const double ref = mp_mu1(c.eps, c.beta0, p.mu1 * (1 + 1e-4), p.alpha * 1.01);
      const double g = naive_grid_mu1(c.eps, c.beta0, 100.0, 1000, 1e-12);
      const double m = naive_maxf_mu1(c.eps, c.beta0, 100.0, 1e-12);
      std::printf("| %.9g | %.9g | %s | %.4g | %.15g | %.15g | %.1e | %.15g | %.15g | %.15g |\n", c.eps, c.beta0, c.why,
                  p.x_fold, p.mu1, ref, std::abs(p.mu1 / ref - 1), g, m, p.mu2);
    }
    return 0;
  }
  // mu1 per point: 60 (eps, beta0) points spanning the domain.
  std::vector<std::pair<double, double>> pts;
  for (double b : {-0.9, 0.5, 1.0})
    for (int i = 0; i < 20; ++i) pts.push_back({0.99 * i / 19.0, b});
  std::vector<double> ours, bis, naive;
  for (auto [e, b] : pts) {
    ours.push_back(median_us([&] { sink = mu1(e, b); }, 21));
    bis.push_back(median_us([&] { sink = bisection_global_mu1(e, b, 1e-12); }, 5));
    naive.push_back(median_us([&] { sink = naive_maxf_mu1(e, b, 1e3, 1e-12); }, 3));
  }
  auto med = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  auto mx = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  std::printf("mu1 per point (60 points, eps in [0, 0.99], beta0 in {-0.9, 0.5, 1}), microseconds:\n");
  std::printf("  ours (bracket + Newton on extended system): median %.1f  max %.1f\n", med(ours), mx(ours));
  std::printf("  bisection on sign of global max, 1e-12:     median %.1f  max %.1f  (ratio %.1fx)\n", med(bis), mx(bis),
              med(bis) / med(ours));
  std::printf("  naive bisection on max f over x<=1e3:       median %.1f  max %.1f  (ratio %.1fx)\n", med(naive),
              mx(naive), med(naive) / med(ours));
  std::printf("hard cases, ours, microseconds (median of 21):");
  for (auto [e, b] : std::vector<std::pair<double, double>>{{0.97, -0.99}, {0.9, -0.999999}, {0.3, -0.9999}, {0.999999, 0.5}, {0.99, 1.0}})
    std::printf("  (%g, %g): %.1f", e, b, median_us([&] { sink = mu1(e, b); }, 21));
  std::printf("\n");
  std::vector<double> eps(200);
  for (int i = 0; i < 200; ++i) eps[i] = i / 199.0;
  const double line = median_us([&] { sink = phase_line(0.5, eps).back().mu1; }, 21);
  const double line_bis = median_us(
      [&] {
        for (double e : eps) sink = e < 1 ? bisection_global_mu1(e, 0.5, 1e-12) : 0.0;
      },
      5);
  std::printf("200-point phase line, beta0 = 0.5, eps in [0, 1], milliseconds:\n");
  std::printf("  ours (continuation + Newton): median %.2f\n", line / 1000);
  std::printf("  bisection per point:          median %.2f  (ratio %.1fx)\n", line_bis / 1000, line_bis / line);
  return 0;
}
