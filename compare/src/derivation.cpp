#include "roughcool/compare/derivation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_montecarlo.hpp"
#include "roughcool/theory/hcs_quadrature.hpp"
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/phase_boundary.hpp"
#include "roughcool/theory/random.hpp"
#include "roughcool/theory/small_mu.hpp"

namespace roughcool::compare {

namespace {

DerivationStep step(std::string eq, std::string claim, std::string a, std::string b, double va, double vb,
                    double discrepancy, double tol, std::string why) {
  DerivationStep s{std::move(eq), std::move(claim), std::move(a), std::move(b), va, vb, discrepancy, tol,
                   std::move(why), false};
  s.passed = std::isfinite(discrepancy) && discrepancy <= tol;
  return s;
}

Vec3 gaussian3(RandomStream& r) { return {r.normal(), r.normal(), r.normal()}; }

// Relative difference; 0 when both are 0 (e.g. every rate at eps = 1, mu = 0), never 0/0.
double rel(double a, double b) { return a == b ? 0.0 : std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

// |a - b| in units of `scale` (a standard error, or the size of the largest term); 0 when the two agree exactly
// (at mu = 0 dR/dtau = 0 has se = 0, at eps = 1, mu = 0 every term is 0), inf when they differ with scale 0.
double z_score(double a, double b, double se) { return a == b ? 0.0 : std::abs(a - b) / se; }

}  // namespace

std::vector<DerivationStep> derivation_walkthrough(const Material& m, const DerivationOptions& o) {
  validate(m);
  if (m.beta_min != -1.0) throw InvalidParameter("beta_min", "-1 (no floor) for the walk through Eqs. (18)-(27)", m.beta_min);
  std::vector<DerivationStep> out;
  const CollisionRule rule(m);
  const double q = m.q, a = 1.0, inertia = q / 4.0;

  // 1-3: the collision rule on random approaching contacts
  {
    RandomStream rng(o.seed, 100);
    double res_n = 0, res_t = 0, res_p = 0, res_L = 0, res_E = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec3 n = gaussian3(rng).normalized();
      PairState p{gaussian3(rng), gaussian3(rng), 2 * gaussian3(rng), 2 * gaussian3(rng)};
      const Vec3 g = contact_velocity(p, n, a);
      if (n.dot(g) >= 0) continue;
      const PairState b = p;
      const auto c = rule.apply(p, n, a);
      const Vec3 g2 = contact_velocity(p, n, a);
      const double s = g.norm();
      res_n = std::max(res_n, std::abs(n.dot(g2) + m.eps * n.dot(g)) / s);
      res_t = std::max(res_t, (n.cross(g2) + c.beta * n.cross(g)).norm() / s);
      res_p = std::max(res_p, ((p.v1 + p.v2) - (b.v1 + b.v2)).norm() / s);
      auto L = [&](const PairState& x) { return Vec3(0.5 * a * n.cross(x.v1 - x.v2) + inertia * (x.w1 + x.w2)); };
      res_L = std::max(res_L, (L(p) - L(b)).norm() / s);
      auto E = [&](const PairState& x) {
        return 0.5 * (x.v1.squaredNorm() + x.v2.squaredNorm()) + 0.5 * inertia * (x.w1.squaredNorm() + x.w2.squaredNorm());
      };
      res_E = std::max(res_E, std::abs((E(p) - E(b)) - c.energy_change) / E(b));
    }
    const std::string why = "rounding: a few ulps of |g| (or of the energy) per collision";
    out.push_back(step("(1), (2)", "the rule restitutes n.g by -eps and n x g by -beta", "raw rule on 2e4 random contacts",
                       "definition", std::max(res_n, res_t), 0, std::max(res_n, res_t), 1e-13, why));
    out.push_back(step("(3), (4)", "linear momentum and angular momentum about the contact point are conserved",
                       "raw rule", "conservation law", std::max(res_p, res_L), 0, std::max(res_p, res_L), 1e-13, why));
    out.push_back(step("(3)-(7)", "energy change = -(1/4)[(1-eps^2) g_n^2 + q/(1+q)(1-beta^2) g_t^2]",
                       "kinetic energies before/after", "closed formula", res_E, 0, res_E, 1e-13, why));
  }
  // 4: continuity of beta at gamma0, Eq. (6)
  {
    const double cot0 = abs_cot_gamma0(m);
    // gamma0 - pi/2 = arctan|cot gamma0| and pi - gamma0 must both be resolvable around gamma0 (mu -> inf puts
    // gamma0 within rounding of pi/2, mu -> 0 within rounding of pi).
    if (std::min(std::atan(cot0), std::atan2(1.0, cot0)) > 1e-6) {
      const double gamma0 = std::numbers::pi / 2 + std::atan(cot0);
      const double d = 1e-9;
      const double jump = std::abs(rule.beta_at_angle(gamma0 - d) - rule.beta_at_angle(gamma0 + d));
      out.push_back(step("(5)-(7)", "beta(gamma) is continuous at the sliding/sticking angle gamma0 of Eq. (6)",
                         "beta(gamma0 - 1e-9)", "beta(gamma0 + 1e-9)", rule.beta_at_angle(gamma0 - d),
                         rule.beta_at_angle(gamma0 + d), jump, 1e-6,
                         "the slope of Eq. (5) times 2e-9, well below 1e-6 unless beta' is huge"));
    }
  }
  // 5-7: the Gaussian average
  const double T = 1.0, R = o.ratio, alpha = R / (q * T);
  const auto closed = hcs_reduced_rates(m, alpha);
  const auto terms = hcs_reduced_rate_terms(m, alpha);
  const double scaleT = std::max({std::abs(terms.trans.normal), std::abs(terms.trans.production), std::abs(terms.trans.friction)});
  const double scaleR = std::max(std::abs(terms.rot.production), std::abs(terms.rot.friction));
  {
    MonteCarloOptions mo;
    mo.samples = o.samples;
    mo.seed = o.seed;
    const auto mc = hcs_rates_montecarlo(m, T, R, mo);
    const auto qd = hcs_reduced_rates_quadrature(m, alpha);
    const double zT = z_score(mc.reduced.trans, qd.reduced.trans, mc.reduced_se.trans);
    const double zR = z_score(mc.reduced.rot, qd.reduced.rot, mc.reduced_se.rot);
    out.push_back(step("(16), (32)-(38)", "the Gaussian average of the raw rule equals the appendix integral over gamma (dT/dtau)",
                       "Monte Carlo over Maxwellians, raw rule", "adaptive quadrature of the gamma integral",
                       mc.reduced.trans, qd.reduced.trans, zT, 5.0, "5 standard errors of the Monte Carlo estimate"));
    out.push_back(step("(17), (32)-(38)", "the same for the rotational rate dR/dtau", "Monte Carlo, raw rule",
                       "quadrature", mc.reduced.rot, qd.reduced.rot, zR, 5.0, "5 standard errors"));
    const double dq = std::max(z_score(qd.reduced.trans, closed.trans, scaleT), z_score(qd.reduced.rot, closed.rot, scaleR));
    out.push_back(step("(39), (40)", "the angular integral has the closed form of hcs_rates.hpp (both rates)",
                       "quadrature", "closed form", qd.reduced.trans, closed.trans, dq, 1e-12,
                       "quadrature error estimate ~1e-14; relative to the largest term (cancellation is intrinsic)"));
    // The printed form cancels as gamma0 -> pi/2 or pi (to ~1e-8 at mu = 1e8): compared where it keeps its digits.
    if (abs_cot_gamma0(m) >= 1e-3 && abs_cot_gamma0(m) <= 1e3) {
      const auto printed = detail::printed_eq18(m, alpha);
      const double dp = std::max(z_score(printed.trans, closed.trans, scaleT), z_score(printed.rot, closed.rot, scaleR));
      out.push_back(step("(18)", "Eq. (18) as printed equals the closed form (away from mu -> 0 and mu -> inf)",
                         "printed Eq. (18)", "closed form", printed.trans, closed.trans, dp, 1e-11,
                         "the printed form cancels as gamma0 -> pi/2 or pi; at moderate mu it keeps ~1e-13"));
    }
  }
  // 8: Haff limit
  {
    Material s = m;
    s.mu = 0;
    const auto r = hcs_reduced_rates(s, alpha);
    const double haff = -(1 - m.eps * m.eps) / 4;
    out.push_back(step("(18), mu = 0", "smooth spheres: dT/dtau = -(1-eps^2)/4 T^{3/2} (Haff), dR/dtau = 0",
                       "closed form at mu = 0", "Haff's law", r.trans, haff,
                       std::abs(r.trans - haff) + std::abs(r.rot), 1e-16, "exact: both are the same expression"));
  }
  // 9: small-mu expansion Eq. (21)
  {
    Material s = m;
    s.mu = 1e-6;
    const double delta = small_mu_delta(s);
    const double alpha_big = 10.0;  // rotation-dominated state where Eq. (21) is the leading term
    const auto full = hcs_reduced_rates(s, alpha_big);
    // Eq. (21) in reduced form (small_mu.hpp): a_R = -K q alpha / sqrt(1 + alpha)
    const double eq21 = small_mu_reduced_rates(s, alpha_big).rot;
    out.push_back(step("(20), (21)", "for mu -> 0 the rotational rate is Eq. (21) to leading order in delta",
                       "closed form at mu = 1e-6, R/(qT) = 10", "Eq. (21)", full.rot, eq21, rel(full.rot, eq21),
                       10 * delta, "the next order is O(delta) relative; delta = " + std::to_string(delta)));
  }
  // 10-12: asymptotic ratio
  const auto state = asymptotic_state(m);
  if (!state.zeros.empty()) {
    const double k0 = state.zeros.front().k, a0 = k0 / q;
    const auto r0 = hcs_reduced_rates(m, a0);
    const auto t0 = hcs_reduced_rate_terms(m, a0);
    const double sc = std::max({std::abs(t0.rot.production), std::abs(t0.rot.friction),
                                k0 * std::abs(t0.trans.normal), k0 * std::abs(t0.trans.production), k0 * std::abs(t0.trans.friction)});
    out.push_back(step("(23)", "a zero x0 of f(x) is a stationary ratio of Eq. (18): a_R - k a_T = 0 at k = q(x0^2-1)",
                       "Eq. (23) zero (asymptotic.hpp)", "rates of Eq. (18) (hcs_rates.hpp)", r0.rot, k0 * r0.trans,
                       std::abs(r0.rot - k0 * r0.trans) / sc, 1e-11,
                       "two independent implementations; the zero is found to ~1e-15, the residual is relative to the terms"));
    const std::array<double, 1> taus{1e12};
    CoolingOptions co;
    co.rtol = 1e-11;
    const auto curve = cool(m, 1.0, 0.0, taus, co);
    const double k_end = curve.points.back().R / curve.points.back().T;
    out.push_back(step("(18), (23)", "from R(0) = 0 the cooling equations end on the smallest (stable) zero",
                       "R/T at tau = 1e12 from Eq. (18)", "smallest zero of Eq. (23)", k_end, k0, rel(k_end, k0), 1e-6,
                       "the approach to the fixed point is algebraic in tau (Haff clock); 1e12 leaves < 1e-6"));
  } else {
    const std::array<double, 2> taus{1e10, 1e12};
    CoolingOptions co;
    co.rtol = 1e-10;
    // From R(0) = 0, unless the material makes no spin at all (mu = 0): then R stays at any R(0), here 1.
    const auto curve = cool(m, 1.0, m.mu == 0 ? 1.0 : 0.0, taus, co);
    const double drift = std::abs(curve.points[1].R / curve.points[0].R - 1);
    out.push_back(step("(18), (23)", "f has no zero: rotational energy survives (R reaches a plateau)",
                       "R(1e12)/R(1e10) - 1 from Eq. (18)", "0 (plateau)", drift, 0, drift, 1e-3,
                       "R approaches its plateau like 1/tau (Eq. 22)"));
  }
  {
    Material inf = m;
    inf.mu = infinity;
    const double k24 = closed_form_ratio_mu_inf(inf);
    const std::array<double, 1> taus{1e12};
    CoolingOptions co;
    co.rtol = 1e-11;
    const auto curve = cool(inf, 1.0, 0.0, taus, co);
    const double k_end = curve.points.back().R / curve.points.back().T;
    out.push_back(step("(24)", "for mu = inf the asymptotic ratio is k = X + sqrt(X^2 + 1)", "Eq. (18) integrated to 1e12",
                       "Eq. (24)", k_end, k24, rel(k_end, k24), 1e-6, "as above"));
  }
  // 13-15: limits and phase boundaries
  if (std::isfinite(abs_cot_gamma0(m)) && abs_cot_gamma0(m) > 0) {
    const AsymptoticFunction f(m);
    const double c = abs_cot_gamma0(m);
    const double L26 = (1 + m.eps) * (1 + m.eps) * m.mu * m.mu / 2 - (1 - m.eps * m.eps) / 2;
    // x with y = c x >= 1e8, where f - L ~ a1/x = e Q pi/(2y) is below 1e-8 (relative to L once L > 1: rounding).
    const double x = 1e9 * std::max(1.0, 0.1 / c);
    if (std::isfinite(L26) && std::isfinite(x))
      out.push_back(step("(26)", "lim f(x) as x -> inf is (1+eps)^2 mu^2/2 - (1-eps^2)/2",
                         c >= 0.1 ? "f(1e9) from Eq. (23)" : "f(1e8/c) from Eq. (23), c = |cot gamma0|",
                         "Eq. (26)", f.f(x), L26, std::abs(f.f(x) - L26) / std::max(1.0, std::abs(L26)), 1e-8,
                         "f - L ~ a1/x with a1 = eta0 (1-q)/q pi/(2c): below 1e-8 at x = 1e9 for moderate c"));
    Material at2 = m;
    at2.mu = mu2(m.eps);
    const double L2 = AsymptoticFunction(at2).limit_large_x();
    out.push_back(step("(27)", "mu2 = sqrt((1-eps)/(1+eps)) makes the large-x limit vanish", "Eq. (26) at mu2", "0", L2,
                       0, std::abs(L2), 1e-15, "rounding"));
    if (m.eps < 1.0) {
      const auto fold = mu1_fold(m.eps, m.beta0, q);
      if (std::isfinite(fold.alpha)) {
        Material at1 = m;
        at1.mu = fold.mu1;
        const AsymptoticFunction f1(at1);
        const double res = std::max(std::abs(f1.f_alpha(fold.alpha)), std::abs(f1.df_dalpha(fold.alpha)) * fold.alpha);
        out.push_back(step("mu1 (fold)", "at mu1 f has a double zero: f = 0 and df/dx = 0",
                           "Newton on the extended system", "0", res, 0, res, 1e-12, "rounding of Eq. (23)"));
        Material below = m, above = m;
        below.mu = fold.mu1 * (1 - 1e-6);
        above.mu = fold.mu1 * (1 + 1e-6);
        const double nb = double(asymptotic_state(below).zeros.size()), na = double(asymptotic_state(above).zeros.size());
        out.push_back(step("mu1 (fold)", "just below mu1 f has no zero, just above it two (for mu1 < mu2)",
                           "zeros at 0.999999 mu1", "zeros at 1.000001 mu1", nb, na,
                           (nb == 0 && (na == 2 || fold.mu1 >= fold.mu2)) ? 0.0 : 1.0, 0.0, "a count, exact"));
      }
    }
  }
  return out;
}

}  // namespace roughcool::compare
