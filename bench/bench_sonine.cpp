// Work-precision of the Sonine solve (docs/benchmarks.md, "Sonine theory"): for each quadrature tolerance, the thread
// CPU time of sonine_stationary and of one sonine_moments call, and the largest error of theta, a20, a02, a11 and of
// the 20 collisional moments against a reference at rel_tol = 1e-14. Materials: the Fig. 2 material (Coulomb
// friction), constant beta0 = 0.5 and a floor. gl15_vs_gl30: the largest difference of the 15- and 30-node rules on a
// piece (the error estimate, a bound on the 15-node error); pieces: after bisection.
// Second part (with a file argument): work-precision of Sonine trajectories over the ODE layer's method and rtol,
// which sonine_trajectory takes (`roughcool sonine --tau-max` uses cvode-bdf at 1e-10): the Fig. 2 material from R(0) = 0.2 with Gaussian statistics
// to tau = 1e4 (25 log-spaced outputs from 0.1), error = the largest over the outputs of |d ln T|, |d ln R|, |d a20|,
// |d a02|, |d a11| against gsl-rk8pd at rtol = atol = 1e-13 (checked against cvode-bdf there), atol = rtol,
// time = median thread CPU time of 3 calls. Writes FILE (gnuplot blocks, one per method: rtol, cpu_ms, error,
// rhs_evals) for bench/plot_sonine.gp and prints the table as CSV. Run: build/bench/bench_sonine [FILE].
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/sonine.hpp"

using namespace roughcool;

namespace {

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double trajectory_error(const SonineTrajectory& a, const SonineTrajectory& b) {
  double e = 0;
  for (std::size_t i = 0; i < std::min(a.points.size(), b.points.size()); ++i) {
    const auto& p = a.points[i];
    const auto& r = b.points[i];
    e = std::max({e, std::abs(std::log(p.T / r.T)), std::abs(std::log(p.R / r.R)), std::abs(p.a.a20 - r.a.a20),
                  std::abs(p.a.a02 - r.a.a02), std::abs(p.a.a11 - r.a.a11)});
  }
  if (a.points.size() != b.points.size()) e = std::max(e, 1.0);  // stopped early: no precision to speak of
  return e;
}

void trajectories(const char* file) {
  Material m;  // the Fig. 2 material
  m.eps = 0.9, m.mu = 0.5, m.beta0 = 0.5;
  SonineStart start;
  start.r0 = 0.2;
  const std::vector<double> taus = log_spaced(0.1, 1e4, 25);
  OdeOptions ref_o;
  ref_o.method = OdeMethod::gsl_rk8pd;
  ref_o.rtol = 1e-13;
  ref_o.atol = 1e-13;  // ln T starts at 0 and the cumulants at 0: absolute control is the natural one
  const SonineTrajectory ref = sonine_trajectory(m, start, taus, {}, ref_o);
  ref_o.method = OdeMethod::cvode_bdf;
  const double ref_check = trajectory_error(sonine_trajectory(m, start, taus, {}, ref_o), ref);
  std::FILE* out = std::fopen(file, "w");
  if (!out) {
    std::perror(file);
    return;
  }
  std::fprintf(out, "# reference: gsl-rk8pd at rtol 1e-13; cvode-bdf at 1e-13 differs from it by %.3g\n", ref_check);
  std::printf("\nmethod,rtol,cpu_ms,error,rhs_evals,steps\n");
  const std::pair<OdeMethod, const char*> methods[] = {{OdeMethod::cvode_bdf, "cvode-bdf"},
                                                       {OdeMethod::cvode_adams, "cvode-adams"},
                                                       {OdeMethod::gsl_rk8pd, "gsl-rk8pd"},
                                                       {OdeMethod::gsl_msbdf, "gsl-msbdf"}};
  for (const auto& [method, name] : methods) {
    std::fprintf(out, "# %s\n# rtol cpu_ms error rhs_evals\n", name);
    for (double rtol : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12}) {
      OdeOptions o;
      o.method = method;
      o.rtol = rtol;
      o.atol = rtol;
      std::vector<double> t;
      SonineTrajectory tr;
      for (int r = 0; r < 3; ++r) {
        const double t0 = thread_cpu_ms();
        tr = sonine_trajectory(m, start, taus, {}, o);
        t.push_back(thread_cpu_ms() - t0);
      }
      std::sort(t.begin(), t.end());
      const double err = trajectory_error(tr, ref);
      std::fprintf(out, "%.0e %.4g %.4g %ld\n", rtol, t[1], err, tr.stats.rhs_evals);
      std::printf("%s,%.0e,%.4g,%.4g,%ld,%ld\n", name, rtol, t[1], err, tr.stats.rhs_evals, tr.stats.steps);
    }
    std::fprintf(out, "\n\n");
  }
  std::printf("# reference check: cvode-bdf at rtol 1e-13 differs from gsl-rk8pd at 1e-13 by %.3g\n", ref_check);
  std::fclose(out);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Material> ms(3);
  ms[0].eps = 0.9, ms[0].mu = 0.5, ms[0].beta0 = 0.5;
  ms[1].eps = 0.9, ms[1].mu = infinity, ms[1].beta0 = 0.5;
  ms[2].eps = 0.8, ms[2].mu = 1.0, ms[2].beta0 = 0.2, ms[2].beta_min = -0.3;
  SonineOptions ref_opt;
  ref_opt.rel_tol = 1e-14;
  std::printf("rel_tol,stationary_ms,moments_us,max_err_stationary,max_rel_err_moments,gl15_vs_gl30,pieces\n");
  for (double tol : {1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 3e-14}) {
    SonineOptions o;
    o.rel_tol = tol;
    double t_st = 0, t_mo = 0, err_st = 0, err_mo = 0, est = 0;
    int pieces = 0;
    for (const Material& m : ms) {
      const SonineStationary ref = sonine_stationary(m, ref_opt);
      double t0 = thread_cpu_ms();
      const SonineStationary st = sonine_stationary(m, o);
      t_st += thread_cpu_ms() - t0;
      err_st = std::max({err_st, std::abs(*st.theta / *ref.theta - 1), std::abs(*st.a20 - *ref.a20),
                         std::abs(*st.a02 - *ref.a02), std::abs(*st.a11 - *ref.a11)});
      const SonineMoments mref = sonine_moments(m, *ref.theta / m.q, ref_opt);
      const int reps = 200;
      t0 = thread_cpu_ms();
      SonineMoments mo;
      for (int r = 0; r < reps; ++r) mo = sonine_moments(m, *ref.theta / m.q, o);
      t_mo += 1e3 * (thread_cpu_ms() - t0) / reps;
      est = std::max(est, mo.rel_error);
      pieces = std::max(pieces, mo.pieces);
      for (int k = 0; k < 5; ++k) {
        double scale = 0;
        for (int j = 0; j < 4; ++j) scale = std::max(scale, std::abs(mref.J[k][j]));
        for (int j = 0; j < 4; ++j) err_mo = std::max(err_mo, std::abs(mo.J[k][j] - mref.J[k][j]) / scale);
      }
    }
    std::printf("%.0e,%.3f,%.2f,%.3e,%.3e,%.3e,%d\n", tol, t_st / ms.size(), t_mo / ms.size(), err_st, err_mo, est, pieces);
  }
  if (argc > 1) trajectories(argv[1]);
}
