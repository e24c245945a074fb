#include "roughcool/theory/hcs_quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <numbers>
#include <vector>

#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool {

namespace {

constexpr double quarter_pi = std::numbers::pi / 4;

// The impact-angle range gamma in [pi/2, pi] is split at gamma = 3pi/4. Below it we integrate in
// delta = gamma - pi/2, above it in delta' = pi - gamma: both are small offsets from an end point, so the
// quadrature nodes and sin/cos of them keep full relative precision near grazing (gamma -> pi/2, where the
// weight concentrates for large alpha) and near head-on impacts (gamma -> pi, where gamma0 lies for small mu).
// Forming gamma = pi/2 + delta in double would cost up to 1e-10 relative accuracy at alpha = 1e12.
enum class Half { grazing, head_on };

struct Segment {
  Half half;
  double lo, hi;
};

struct Moments {
  double N = 0, M1 = 0, M2 = 0, rel_error = 0;
};

// Integrands at one node. sn = |cos gamma| = |g_n|/|g|, cs = sin gamma = |g_t|/|g|.
struct Integrand {
  const CollisionRule& rule;
  double alpha;
  // W / (1+alpha) = 2 (1+alpha) sn cs / (1 + alpha sn^2)^3. W itself peaks at ~alpha^{3/2} near sn ~ alpha^{-1/2}
  // and overflows for alpha > 1e200; the scaled weight peaks at ~alpha^{1/2}, and (1+alpha) sn^2 is O(1) there.
  double scaled_weight(double sn, double cs) const {
    const double d = 1.0 + alpha * sn * sn;
    return 2.0 * sn * cs * ((1.0 + alpha) / d) / (d * d);
  }
  // eta(gamma) from the one collision rule (Eq. (7) with the beta_min floor). CollisionRule::eta is the rule's
  // own clamp in eta; going through beta_at_angle and eta_of_beta would give the same value but round 1 + beta
  // near beta = -1 and so lose the relative accuracy of small eta (mu -> 0, grazing impacts).
  double eta(double sn, double cs) const { return rule.eta(sn, cs); }
};

std::vector<Segment> segments(const Material& m, double alpha) {
  std::vector<double> grazing{0.0, quarter_pi}, head_on{0.0, quarter_pi};
  // A kink of eta where (1+eps) mu |cot gamma| / 2 = e, i.e. tan(delta) = 2 e / ((1+eps) mu).
  auto add_kink = [&](double e) {
    if (!(e > 0.0) || std::isinf(m.mu)) return;  // no kink: eta = eta0 everywhere (mu = inf) or no floor
    const double k = (1.0 + m.eps) * m.mu;
    const double d = std::atan2(2.0 * e, k);
    if (d < quarter_pi) {
      if (d > 0.0) grazing.push_back(d);
    } else {
      const double d_head = std::atan2(k, 2.0 * e);  // pi/2 - d, without the subtraction
      if (d_head > 0.0) head_on.push_back(d_head);
    }
  };
  add_kink(eta0(m));      // gamma0, Eq. (6): sticking <-> sliding
  add_kink(eta_min(m));   // the floor angle: sliding <-> beta_min
  // Large alpha: the weight peaks at delta ~ 1/sqrt(alpha) with a t/(1+t^2)^3 shape in t = sqrt(alpha) delta;
  // breakpoints at t = 4^k / 4 make every piece smooth on its own scale.
  if (alpha > 16.0) {
    for (double t = 0.25; t < 0.5 * std::sqrt(alpha); t *= 4.0) grazing.push_back(std::asin(t / std::sqrt(alpha)));
  }
  std::vector<Segment> out;
  for (auto [half, pts] : {std::pair{Half::grazing, &grazing}, std::pair{Half::head_on, &head_on}}) {
    std::sort(pts->begin(), pts->end());
    pts->erase(std::unique(pts->begin(), pts->end()), pts->end());
    for (std::size_t i = 0; i + 1 < pts->size(); ++i) out.push_back({half, (*pts)[i], (*pts)[i + 1]});
  }
  return out;
}

// GSL's QAG with the 61-point Gauss-Kronrod rule on one smooth piece. (Boost 1.74's adaptive gauss_kronrod
// compares an unscaled error estimate with a scaled tolerance, so on short pieces it bisects to max_depth and
// reports errors ~1e-12 for integrals it has to 1e-16; QAG has no such problem.)
class Qag {
 public:
  explicit Qag(std::size_t limit) : limit_(limit), ws_(gsl_integration_workspace_alloc(limit)) {
    if (!ws_) throw SolverFailure("HCS quadrature: cannot allocate the GSL workspace");
  }
  ~Qag() { gsl_integration_workspace_free(ws_); }
  Qag(const Qag&) = delete;
  Qag& operator=(const Qag&) = delete;

  template <class F>
  double operator()(F& f, double lo, double hi, double rel_tol, double& abs_err) {
    gsl_function gf;
    gf.function = [](double x, void* p) { return (*static_cast<F*>(p))(x); };
    gf.params = &f;
    double result = 0;
    const int status = gsl_integration_qag(&gf, lo, hi, 0.0, rel_tol, limit_, GSL_INTEG_GAUSS61, ws_, &result, &abs_err);
    // GSL_EROUND (roundoff detected) still returns the best estimate and its error; the caller checks the error.
    if (status != GSL_SUCCESS && status != GSL_EROUND)
      throw SolverFailure(fmt::format("HCS quadrature: GSL qag failed on [{}, {}]: {}", lo, hi, gsl_strerror(status)));
    return result;
  }

 private:
  std::size_t limit_;
  gsl_integration_workspace* ws_;
};

Moments integrate(const Material& m, double alpha, const QuadratureOptions& opt, int& n_intervals) {
  const CollisionRule rule(m);
  const Integrand in{rule, alpha};
  // The default GSL handler aborts the program; here errors come back as return codes (restored on exit).
  struct HandlerGuard {
    gsl_error_handler_t* previous = gsl_set_error_handler_off();
    ~HandlerGuard() { gsl_set_error_handler(previous); }
  } guard;
  Qag qag(opt.limit);
  Moments mo;
  double err[3] = {0, 0, 0};
  const auto segs = segments(m, alpha);
  n_intervals = static_cast<int>(segs.size());
  {
    for (const Segment& s : segs) {
      // (sn, cs) = (|cos gamma|, sin gamma) at the node x of this half.
      auto angle = [&](double x, double& sn, double& cs) {
        if (s.half == Half::grazing) {
          sn = std::sin(x);
          cs = std::cos(x);
        } else {
          sn = std::cos(x);
          cs = std::sin(x);
        }
      };
      auto f_n = [&](double x) {
        double sn, cs;
        angle(x, sn, cs);
        const double sn_scaled = sn * std::sqrt(1.0 + alpha);
        return in.scaled_weight(sn, cs) * sn_scaled * sn_scaled;
      };
      auto f_1 = [&](double x) {
        double sn, cs;
        angle(x, sn, cs);
        return in.scaled_weight(sn, cs) * cs * cs * in.eta(sn, cs);
      };
      auto f_2 = [&](double x) {
        double sn, cs;
        angle(x, sn, cs);
        const double e = in.eta(sn, cs);
        return in.scaled_weight(sn, cs) * cs * cs * e * e;
      };
      double e0 = 0, e1 = 0, e2 = 0;
      mo.N += qag(f_n, s.lo, s.hi, opt.rel_tol, e0);
      mo.M1 += qag(f_1, s.lo, s.hi, opt.rel_tol, e1);
      mo.M2 += qag(f_2, s.lo, s.hi, opt.rel_tol, e2);
      err[0] += e0;
      err[1] += e1;
      err[2] += e2;
    }
  }
  // M1 and M2 were integrated with W / (1+alpha); N with W / (1+alpha) times (1+alpha) sn^2.
  mo.M1 *= 1.0 + alpha;
  mo.M2 *= 1.0 + alpha;
  err[1] *= 1.0 + alpha;
  err[2] *= 1.0 + alpha;
  // All three integrands are >= 0, so the error estimates relative to the moments are true relative errors.
  const double r0 = err[0] / mo.N;
  const double r1 = mo.M1 > 0 ? err[1] / mo.M1 : 0.0;
  const double r2 = mo.M2 > 0 ? err[2] / mo.M2 : 0.0;
  mo.rel_error = std::max({r0, r1, r2});
  return mo;
}

}  // namespace

QuadratureRates hcs_reduced_rates_quadrature(const Material& m, double alpha, const QuadratureOptions& opt) {
  validate(m);
  validate_alpha(alpha);
  if (!(opt.rel_tol > 0.0)) throw InvalidParameter("rel_tol", "(0, inf)", opt.rel_tol);
  QuadratureRates r;
  const Moments mo = integrate(m, alpha, opt, r.intervals);
  if (!(mo.rel_error <= 10.0 * opt.rel_tol))
    throw SolverFailure(fmt::format("HCS quadrature: relative error estimate {:.3g} above tolerance {:.3g} "
                                    "(alpha = {})", mo.rel_error, opt.rel_tol, alpha));
  r.N = mo.N;
  r.M1 = mo.M1;
  r.M2 = mo.M2;
  r.rel_error = mo.rel_error;
  // alpha/(1+alpha) and 1/(1+alpha) formed once: exact enough and finite for every alpha < inf.
  const double inv1a = 1.0 / (1.0 + alpha), a_over = alpha / (1.0 + alpha);
  // Appendix, integral before Eq. (39): 2/m dE_tr -> 2 eta (eta - 1/(1+alpha)) sin^2 gamma - (1-eps^2)/2 cos^2 gamma.
  r.terms.trans.normal = -0.5 * (1.0 - m.eps * m.eps) * mo.N;
  r.terms.trans.production = 2.0 * mo.M2;
  r.terms.trans.friction = -2.0 * mo.M1 * inv1a;
  // Rotational analogue (docs/rates.md): 2/m dE_rot = (4 eta^2/q) g_t^2 - 2 a eta g.k
  //   -> 2 eta (eta/q - alpha/(1+alpha)) sin^2 gamma after the Gaussian integral over k.
  r.terms.rot.normal = 0.0;
  r.terms.rot.production = 2.0 * mo.M2 / m.q;
  r.terms.rot.friction = -2.0 * mo.M1 * a_over;
  r.reduced.trans = r.terms.trans.normal + r.terms.trans.production + r.terms.trans.friction;
  r.reduced.rot = r.terms.rot.production + r.terms.rot.friction;
  return r;
}

}  // namespace roughcool
