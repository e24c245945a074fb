// Cost and accuracy of the four ways to get the HCS rates at one state: the closed form (hcs_reduced_rates),
// the printed Eq. (18) (detail::printed_eq18), quadrature and Monte Carlo (1e4 and 1e6 samples).
// Usage: bench_rates [repeats]. Results and the machine are recorded in docs/bench/rates.md.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "roughcool/theory/hcs_montecarlo.hpp"
#include "roughcool/theory/hcs_quadrature.hpp"
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/random.hpp"

using namespace roughcool;

namespace {

double thread_cpu_ns() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Timing {
  double wall_ns, cpu_ns;  // medians per evaluation
};

// Median over `repeats` batches of the cost of one call of f(i), i = 0..batch-1.
template <class F>
Timing time_per_call(F&& f, int batch, int repeats) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ns();
    for (int i = 0; i < batch; ++i) f(i);
    const double c1 = thread_cpu_ns();
    const auto t1 = std::chrono::steady_clock::now();
    wall.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / batch);
    cpu.push_back((c1 - c0) / batch);
  }
  return {median(wall), median(cpu)};
}

double max_abs(const RateTerms& t) { return std::max({std::abs(t.normal), std::abs(t.production), std::abs(t.friction)}); }

struct Point {
  Material m;
  double alpha;
};

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 21;
  if (repeats < 1 || repeats > 100000) {  // atoi gives 0 for a non-number
    std::fprintf(stderr, "bench_rates: repeats = '%s' is out of range: allowed an integer in [1, 100000]\n", argv[1]);
    return 2;
  }
  // States: the paper's materials (Fig. 2, Fig. 3, Fig. 8, with and without a floor) at alpha log-spaced in
  // [1e-3, 1e3]; the same set for every method.
  std::vector<Material> mats;
  auto add = [&](double eps, double mu, double beta0, double beta_min) {
    Material m;
    m.eps = eps;
    m.mu = mu;
    m.beta0 = beta0;
    m.beta_min = beta_min;
    mats.push_back(m);
  };
  add(0.9, 0.5, 0.5, -1.0);
  add(0.3, 0.2, 0.5, -1.0);
  add(0.87, 0.25, 0.43, -1.0);
  add(0.3, 0.2, 0.5, -0.6);
  std::vector<Point> pts;
  for (const auto& m : mats)
    for (int k = 0; k < 64; ++k) pts.push_back({m, std::pow(10.0, -3.0 + 6.0 * k / 63.0)});
  const int n = static_cast<int>(pts.size());
  std::vector<Point> coulomb;  // the printed form has no floor
  for (const auto& p : pts)
    if (p.m.beta_min == -1.0) coulomb.push_back(p);

  volatile double sink = 0;
  const Timing t_closed = time_per_call([&](int i) { sink = sink + hcs_reduced_rates(pts[i % n].m, pts[i % n].alpha).trans; },
                                        100 * n, repeats);
  const int nc = static_cast<int>(coulomb.size());
  const Timing t_printed = time_per_call(
      [&](int i) { sink = sink + detail::printed_eq18(coulomb[i % nc].m, coulomb[i % nc].alpha).trans; }, 100 * nc, repeats);
  const Timing t_quad = time_per_call(
      [&](int i) { sink = sink + hcs_reduced_rates_quadrature(pts[i % n].m, pts[i % n].alpha).reduced.trans; }, n,
      std::max(3, repeats / 4));
  auto mc_timing = [&](std::uint64_t samples) {
    MonteCarloOptions o;
    o.samples = samples;
    return time_per_call(
        [&](int i) {
          o.stream = static_cast<std::uint64_t>(i);
          const auto& p = pts[(i * 37) % n];
          sink = sink + hcs_rates_montecarlo(p.m, 1.0, p.alpha * p.m.q, o).dT_dtau;
        },
        samples >= 1000000 ? 1 : 20, samples >= 1000000 ? 5 : std::max(3, repeats / 4));
  };
  const Timing t_mc4 = mc_timing(10000), t_mc6 = mc_timing(1000000);

  // Accuracy against the quadrature (itself checked to ~1e-16 by analytic limits), relative to the largest
  // term of each rate (the scale at which cancellation near a zero of a rate is unavoidable).
  double err_closed = 0, err_printed = 0;
  for (const auto& p : pts) {
    const auto q = hcs_reduced_rates_quadrature(p.m, p.alpha);
    const auto c = hcs_reduced_rates(p.m, p.alpha);
    err_closed = std::max({err_closed, std::abs(c.trans - q.reduced.trans) / max_abs(q.terms.trans),
                           std::abs(c.rot - q.reduced.rot) / max_abs(q.terms.rot)});
    if (p.m.beta_min == -1.0) {
      const auto pr = detail::printed_eq18(p.m, p.alpha);
      err_printed = std::max({err_printed, std::abs(pr.trans - q.reduced.trans) / max_abs(q.terms.trans),
                              std::abs(pr.rot - q.reduced.rot) / max_abs(q.terms.rot)});
    }
  }
  // Printed form at the ends of the mu range (where cancellation is expected).
  double err_printed_extreme = 0;
  for (double mu : {1e-8, 1e-6, 1e6, 1e8})
    for (double alpha : {0.01, 1.0, 100.0}) {
      Material m;
      m.eps = 1.0;
      m.mu = mu;
      m.beta0 = 0.5;
      const auto q = hcs_reduced_rates_quadrature(m, alpha);
      const auto pr = detail::printed_eq18(m, alpha);
      err_printed_extreme = std::max({err_printed_extreme, std::abs(pr.trans - q.reduced.trans) / max_abs(q.terms.trans),
                                      std::abs(pr.rot - q.reduced.rot) / max_abs(q.terms.rot)});
    }
  // Monte Carlo: observed error and standard error (median over 16 states), relative to the largest term.
  auto mc_error = [&](std::uint64_t samples, int states) {
    std::vector<double> err, se;
    for (int s = 0; s < states; ++s) {
      const auto& p = pts[(s * 53) % n];
      MonteCarloOptions o;
      o.samples = samples;
      o.stream = 1000 + static_cast<std::uint64_t>(s);
      const auto r = hcs_rates_montecarlo(p.m, 1.0, p.alpha * p.m.q, o);
      const auto t = hcs_reduced_rate_terms(p.m, p.alpha);
      const auto c = hcs_reduced_rates(p.m, p.alpha);
      err.push_back(std::abs(r.reduced.trans - c.trans) / max_abs(t.trans));
      se.push_back(r.reduced_se.trans / max_abs(t.trans));
    }
    return std::pair{median(err), median(se)};
  };
  const auto [mc4_err, mc4_se] = mc_error(10000, 16);
  const auto [mc6_err, mc6_se] = mc_error(1000000, 4);

  std::printf("# bench_rates: %d states (4 materials x 64 alpha in [1e-3, 1e3]), %d repeats\n", n, repeats);
  std::printf("method,median_wall_ns,median_cpu_ns,error_vs_quadrature\n");
  std::printf("closed,%.1f,%.1f,%.2e\n", t_closed.wall_ns, t_closed.cpu_ns, err_closed);
  std::printf("printed_eq18,%.1f,%.1f,%.2e (moderate mu; %.2e at mu in {1e-8,1e-6,1e6,1e8}, eps=1)\n", t_printed.wall_ns,
              t_printed.cpu_ns, err_printed, err_printed_extreme);
  std::printf("quadrature,%.1f,%.1f,0 (reference)\n", t_quad.wall_ns, t_quad.cpu_ns);
  std::printf("montecarlo_1e4,%.1f,%.1f,%.2e (median |error|; median standard error %.2e)\n", t_mc4.wall_ns, t_mc4.cpu_ns,
              mc4_err, mc4_se);
  std::printf("montecarlo_1e6,%.1f,%.1f,%.2e (median |error|; median standard error %.2e)\n", t_mc6.wall_ns, t_mc6.cpu_ns,
              mc6_err, mc6_se);
  std::printf("# ratios (cpu): quadrature/closed = %.0f, montecarlo_1e6/closed = %.0f, printed/closed = %.2f\n",
              t_quad.cpu_ns / t_closed.cpu_ns, t_mc6.cpu_ns / t_closed.cpu_ns, t_printed.cpu_ns / t_closed.cpu_ns);
  return sink == 12345.678 ? 1 : 0;
}
