#include "roughcool/compare/derivation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "roughcool/sim/simulation.hpp"
#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/hcs_montecarlo.hpp"
#include "roughcool/theory/hcs_quadrature.hpp"
#include "roughcool/theory/phase_boundary.hpp"
#include "roughcool/theory/random.hpp"
#include "roughcool/theory/small_mu.hpp"

namespace roughcool::compare {

namespace {

constexpr double pi = std::numbers::pi;

// What a step says about itself before it is evaluated.
struct StepText {
  const char* equations;
  const char* claim;
  const char* formulas;
};

DerivationStep begin(int number, const StepText& t) {
  DerivationStep s;
  s.number = number;
  s.equations = t.equations;
  s.claim = t.claim;
  s.formulas = t.formulas;
  return s;
}

DerivationStep& compared(DerivationStep& s, std::string a, std::string b, double va, double vb, double discrepancy,
                         double tol, std::string why, Discrepancy unit = Discrepancy::relative) {
  s.route_a = std::move(a);
  s.route_b = std::move(b);
  s.value_a = va;
  s.value_b = vb;
  s.unit = unit;
  s.discrepancy = discrepancy;
  s.tolerance = tol;
  s.why = std::move(why);
  s.status = std::isfinite(discrepancy) && discrepancy <= tol ? StepStatus::agrees : StepStatus::disagrees;
  s.passed = s.status != StepStatus::disagrees;
  return s;
}

// A check that was posed but could not be carried out (an integration failing on a well-posed problem): a failure.
DerivationStep& failed_check(DerivationStep& s, std::string reason) {
  s.status = StepStatus::disagrees;
  s.passed = false;
  s.why = std::move(reason);
  return s;
}

DerivationStep& not_applicable(DerivationStep& s, std::string reason) {
  s.status = StepStatus::not_applicable;
  s.passed = true;
  s.why = std::move(reason);
  return s;
}

// Relative difference; 0 when both are 0 (e.g. every rate at eps = 1, mu = 0), never 0/0.
double rel(double a, double b) { return a == b ? 0.0 : std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }
// |a - b| relative to a stated scale (the largest term of a sum whose terms cancel); 0 when a == b.
double rel_to(double a, double b, double scale) { return a == b ? 0.0 : std::abs(a - b) / scale; }
// |a - b| in standard errors; 0 when the two agree exactly (at mu = 0 dR/dtau = 0 has se = 0).
double z_score(double a, double b, double se) { return a == b ? 0.0 : std::abs(a - b) / se; }

double largest_term(const RateTerms& t) {
  return std::max({std::abs(t.normal), std::abs(t.production), std::abs(t.friction)});
}

Vec3 gaussian3(RandomStream& r) { return {r.normal(), r.normal(), r.normal()}; }

// ---- 1. The collision rule -------------------------------------------------------------------------------------

struct RuleResiduals {
  double restitution = 0, momentum = 0, energy = 0;
};

// The raw rule on random approaching contacts, residuals relative to |g| (or to the pair's energy).
RuleResiduals rule_residuals(const Material& m, std::uint64_t seed) {
  const CollisionRule rule(m);
  const double a = 1.0, inertia = m.q / 4.0;
  RandomStream rng(seed, 100);
  RuleResiduals r;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 n = gaussian3(rng).normalized();
    PairState p{gaussian3(rng), gaussian3(rng), 2 * gaussian3(rng), 2 * gaussian3(rng)};
    const Vec3 g = contact_velocity(p, n, a);
    if (n.dot(g) >= 0) continue;
    const PairState b = p;
    const auto c = rule.apply(p, n, a);
    const Vec3 g2 = contact_velocity(p, n, a);
    const double s = g.norm();
    r.restitution = std::max({r.restitution, std::abs(n.dot(g2) + m.eps * n.dot(g)) / s,
                              (n.cross(g2) + c.beta * n.cross(g)).norm() / s});
    auto L = [&](const PairState& x) { return Vec3(0.5 * a * n.cross(x.v1 - x.v2) + inertia * (x.w1 + x.w2)); };
    // Linear momentum relative to |g|; angular momentum about the contact relative to the spins' scale.
    const double wscale = inertia * (b.w1.norm() + b.w2.norm()) + s;
    r.momentum = std::max({r.momentum, ((p.v1 + p.v2) - (b.v1 + b.v2)).norm() / s, (L(p) - L(b)).norm() / wscale});
    auto E = [&](const PairState& x) {
      return 0.5 * (x.v1.squaredNorm() + x.v2.squaredNorm()) + 0.5 * inertia * (x.w1.squaredNorm() + x.w2.squaredNorm());
    };
    r.energy = std::max(r.energy, std::abs((E(p) - E(b)) - c.energy_change) / E(b));
  }
  return r;
}

constexpr StepText text_restitution{
    "(1), (2)", "the rule restitutes the normal contact velocity by -eps and the tangential one by -beta",
    "g = v1 - v2 + (a/2) n x (w1 + w2)\n"
    "n.g' = -eps n.g        (1)\n"
    "n x g' = -beta n x g   (2)"};
constexpr StepText text_momentum{
    "(3), (4)", "linear momentum and angular momentum about the contact point are conserved",
    "dv = -(1+eps)/2 g_n n - eta g_t,   v1' = v1 + dv,  v2' = v2 - dv\n"
    "dw = (2 eta/(q a)) n x g_t,        w1' = w1 + dw,  w2' = w2 + dw\n"
    "eta = q (1 + beta) / (2 (1 + q))"};
constexpr StepText text_energy{
    "(3)-(7)", "energy change per collision = -(1/4)[(1-eps^2) g_n^2 + q/(1+q)(1-beta^2) g_t^2]",
    "dE = -(m/4) [ (1-eps^2) g_n^2 + q/(1+q) (1-beta^2) |g_t|^2 ]"};
constexpr StepText text_continuity{
    "(5)-(7)", "beta is continuous at the sliding/sticking angle gamma0 of Eq. (6), the sliding branch is Coulomb's",
    "beta*(gamma) = -1 - (1+q)/q (1+eps) mu cot(gamma)             (5)\n"
    "cot(gamma0) = -q/(1+q) (1+beta0)/(1+eps) / mu                  (6)\n"
    "beta(gamma) = min{ beta0, beta*(gamma) }                       (7)\n"
    "eta = min{ eta0, (1+eps)/2 mu |g_n|/|g_t| }:  eta = eta0 (1 - h) at |g_n|/|g_t| = |cot gamma0| (1 - h)"};

DerivationStep step_continuity(const Material& m, int number) {
  DerivationStep s = begin(number, text_continuity);
  const double c = abs_cot_gamma0(m);
  if (m.mu == 0) return not_applicable(s, "mu = 0: every contact slides with eta = 0, there is no sticking range");
  if (std::isinf(m.mu)) return not_applicable(s, "mu = inf: every contact sticks with beta0, there is no sliding range");
  if (!std::isfinite(c)) return not_applicable(s, "mu so small that |cot gamma0| overflows: every contact slides");
  // The edge is |g_n|/|g_t| = c; on the sliding side eta is proportional to |g_n|/|g_t|, so a relative offset h
  // either side moves eta by at most h relative: a jump would show as O(1).
  // The sliding branch itself is checked too: there eta = (1+eps)/2 mu |g_n|/|g_t| = eta0 (1 - h) at the probe,
  // since |cot gamma0| = 2 eta0/((1+eps) mu) (Eq. (6)); a factor wrong in that branch would show as O(1).
  const CollisionRule rule(m);
  const double h = 1e-6, e0 = eta0(m);
  const double below = rule.eta(c * (1 - h), 1.0), above = rule.eta(c * (1 + h), 1.0);
  const double sliding = e0 * (1 - h);
  const double d = std::max(rel(below, sliding), rel(above, e0));
  return compared(s, "eta of the rule at |g_n|/|g_t| = |cot gamma0| (1 - 1e-6) (slides)",
                  "eta0 (1 - 1e-6), the sliding branch (1+eps)/2 mu |g_n|/|g_t| there", below, sliding, d, 1e-12,
                  "rounding; also eta = eta0 at |cot gamma0| (1 + 1e-6) (sticks), so eta is continuous at the edge");
}

// ---- 2. The Gaussian average ------------------------------------------------------------------------------------

constexpr StepText text_mc_trans{
    "(16), (32)-(38)",
    "the Gaussian average of the raw rule equals the appendix integral over the impact angle (dT/dtau)",
    "(1/nu) dT_tr/dt = (sqrt(pi)/4) E[ max(0, -g_n) dE_tr ]   over Maxwellians at T_tr, T_rot\n"
    "= -2 T_tr^{3/2} (1+alpha)^2 Int_{pi/2}^{pi} dgam sin(gam) cos(gam)/(1 + alpha cos^2 gam)^3\n"
    "    x ( 2 eta [eta - 1/(1+alpha)] sin^2 gam - (1-eps^2)/2 cos^2 gam ),   alpha = T_rot/(q T_tr)"};
constexpr StepText text_mc_rot{
    "(17), (32)-(38)", "the same for the rotational rate dR/dtau",
    "(1/nu) dT_rot/dt = (sqrt(pi)/4) E[ max(0, -g_n) dE_rot ]\n"
    "= -2 T_tr^{3/2} (1+alpha)^2 Int dgam sin(gam) cos(gam)/(1 + alpha cos^2 gam)^3 "
    "x 2 eta [eta/q - alpha/(1+alpha)] sin^2 gam"};

struct GaussianAverage {
  MonteCarloRates mc;
  QuadratureRates qd;
};

GaussianAverage gaussian_average(const Material& m, const DerivationOptions& o) {
  MonteCarloOptions mo;
  mo.samples = o.samples;
  mo.seed = o.seed;
  return {hcs_rates_montecarlo(m, 1.0, o.ratio, mo), hcs_reduced_rates_quadrature(m, o.ratio / m.q)};
}

// A bound on the rounding error of the Monte Carlo mean, in reduced units (T = 1). Each sample adds
// |g_n| dE, and dE is a sum of products whose terms are far larger than dE itself when they cancel: at eps = 1
// the normal parts -(1+eps)/2 g_n^2 and (1+eps)^2/4 g_n^2 of dE_tr cancel exactly, leaving the O(eta0) tangential
// part, which at eta0 = 5e-19 is below the rounding of g_n^2. Such an error is not random (a sample whose signal is
// below half an ulp of g_n^2 gives exactly 0), so it is not in the standard error and does not average out: it
// biases the mean by up to a few ulps of the terms. Per sample |error| <= 4 u |g_n| (|dv| |v12| + |dv|^2) with
// |dv| <= |g_n| + eta0 |g_t| (plus u |g_n| |g_t| from the spin part of g_n), and the Gaussian moments
// (g_n ~ N(0, 2), g_t and v12_t ~ N(0, 2(1+alpha)) and N(0, 2) per tangential component, c = sqrt(pi)/8) give
//   c E[...] <= 3 + s + 3 eta0 s + eta0^2 s^2,   s = sqrt(1+alpha)      (translation)
//   c E[...] <= eta0 sqrt(alpha (1+alpha)) + eta0^2 (1+alpha)/q         (rotation: dE_rot = I (dw.w12 + |dw|^2)).
// Twice that, times 4 u, is the bound used; at the paper's materials it is 1e-15 against standard errors of 1e-4.
double montecarlo_rounding_bound(const Material& m, double alpha, bool rotation) {
  const double u = std::numeric_limits<double>::epsilon() / 2, e = eta0(m), s = std::sqrt(1 + alpha);
  const double moments = rotation ? e * std::sqrt(alpha * (1 + alpha)) + e * e * (1 + alpha) / m.q
                                  : 3 + s + 3 * e * s + e * e * s * s;
  return 8 * u * moments;
}

DerivationStep step_mc(const Material& m, const GaussianAverage& g, const DerivationOptions& o, int number,
                       bool rotation) {
  DerivationStep s = begin(number, rotation ? text_mc_rot : text_mc_trans);
  const double a = rotation ? g.mc.reduced.rot : g.mc.reduced.trans;
  const double b = rotation ? g.qd.reduced.rot : g.qd.reduced.trans;
  const double se = rotation ? g.mc.reduced_se.rot : g.mc.reduced_se.trans;
  const double floor = montecarlo_rounding_bound(m, o.ratio / m.q, rotation);
  return compared(s, fmt::format("Monte Carlo, raw rule, {:.0e} pairs at R/T = {}", double(o.samples), o.ratio),
                  "adaptive quadrature of the impact-angle integral", a, b, z_score(a, b, se + floor), 5.0,
                  fmt::format("5 standard errors of the Monte Carlo estimate (false alarm 6e-7; the seed is fixed), "
                              "each widened by the bound {:.1e} on the rounding of the energy changes",
                              floor),
                  Discrepancy::sigma);
}

// ---- Eq. (19) ----------------------------------------------------------------------------------------------------

constexpr StepText text_cs_diameter{
    "(19), a = diameter",
    "rho = (4 pi/3) a^3 N/V = 0.101 with a the diameter is 8 packing fractions: phi = 0.012625",
    "phi = (pi/6) a^3 N/V = rho/8\n"
    "g(a) = (1 - phi/2)/(1 - phi)^3                     (19), Carnahan-Starling\n"
    "Z = (1 + phi + phi^2 - phi^3)/(1 - phi)^3 = 1 + 4 phi g(a)   (equation of state)"};
constexpr StepText text_cs_radius{
    "(19), a = radius", "read with a as the radius, rho = 0.101 is the packing fraction itself",
    "phi = rho = 0.101\n"
    "g(a) = (1 - phi/2)/(1 - phi)^3,   Z = 1 + 4 phi g(a)"};

DerivationStep step_carnahan_starling(int number, bool diameter) {
  DerivationStep s = begin(number, diameter ? text_cs_diameter : text_cs_radius);
  const double phi = diameter ? 0.101 / 8 : 0.101;
  const double z = (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
  const double from_z = (z - 1) / (4 * phi);
  const double g = carnahan_starling_g(phi);
  // What the reading means for the paper's box of N = 3250 (diameter 1): n = 6 phi/pi, side L = (N/n)^(1/3), Enskog
  // mean free path l = 1/(sqrt(2) pi n g) = 1/(6 sqrt(2) phi g).
  const double side = std::cbrt(3250 * pi / (6 * phi)), path = 1 / (6 * std::sqrt(2.0) * phi * g);
  s.claim += fmt::format("; N = 3250 fill a box of {:.1f} diameters = {:.1f} mean free paths", side, side / path);
  return compared(s, fmt::format("Eq. (19) at phi = {}", phi),
                  "(Z - 1)/(4 phi) of the Carnahan-Starling equation of state", g, from_z, rel(g, from_z), 1e-14,
                  "rounding: the two are the same rational function");
}

// ---- 3. The impact-angle integral in closed form ----------------------------------------------------------------

constexpr StepText text_closed{
    "(39), (40)", "the angular integral has a closed form in two moments A, B (both rates)",
    "u = sin^2(phi),  tan(pi - gamma) = sqrt(1+alpha) tan(phi)\n"
    "a_T = -(1-eps^2)/4 + 2 (1+alpha) B - 2 A,    a_R = 2 (1+alpha) B/q - 2 alpha A\n"
    "A = Int_0^1 eta u du,  B = Int_0^1 eta^2 u du,  eta = min{eta0, c sqrt((1-u)/u)},  c = (1+eps) mu/(2 sqrt(1+alpha))\n"
    "B = eta0^2 u0/2,   A = eta0 (u0^2/2 + w0 J(w0)),   J(w) = (z - sin z)/16,  z = 4 arctan(1/w)\n"
    "w0 = 1/(sqrt(1+alpha) |cot gamma0|),   u0 = w0^2/(1 + w0^2)"};

DerivationStep step_closed_form(const Material& m, const DerivationOptions& o, int number) {
  DerivationStep s = begin(number, text_closed);
  const double alpha = o.ratio / m.q;
  const auto closed = hcs_reduced_rates(m, alpha);
  const auto terms = hcs_reduced_rate_terms(m, alpha);
  const auto qd = hcs_reduced_rates_quadrature(m, alpha);
  const double d = std::max(rel_to(qd.reduced.trans, closed.trans, largest_term(terms.trans)),
                            rel_to(qd.reduced.rot, closed.rot, largest_term(terms.rot)));
  return compared(s, "quadrature (a_T)", "closed form (a_T)", qd.reduced.trans, closed.trans, d, 1e-12,
                  "both rates, relative to their largest term (the terms cancel near a zero of a rate); "
                  "quadrature error estimate 1e-14");
}

constexpr StepText text_printed{
    "(18)", "Eq. (18) as printed (cos gamma0 in the arctan denominators) equals the closed form",
    "a_T = -{ (1-eps^2)/4 - eta_c^2 (1+alpha)/(1 + alpha cos^2 gamma0)\n"
    "         + eta_c/2 [ sin gamma0/(1 + alpha cos^2 gamma0) + arctan(sqrt(1+alpha) cot gamma0)/(sqrt(1+alpha) cos gamma0) ] }\n"
    "a_R = eta_c/(2q) { 2 eta_c (1+alpha)/(1 + alpha cos^2 gamma0) - q alpha [ same bracket ] }\n"
    "eta_c = eta0 sin(gamma0)"};

}  // namespace

DerivationStep check_printed_eq18(const Material& m, double alpha, const RatesFormula& candidate) {
  DerivationStep s = begin(0, text_printed);
  const double c = abs_cot_gamma0(m);
  // The printed form cancels as gamma0 -> pi/2 (its arctan(sqrt(1+alpha) cot gamma0)/(sqrt(1+alpha) cos gamma0) is
  // 0/0, tending to 1/sin gamma0 -> 1) and gamma0 -> pi (terms of size 1 cancel to O(delta)); with large alpha the
  // products 1 + alpha cos^2 gamma0 lose digits too.
  if (!(c >= 1e-3 && c <= 1e3))
    return not_applicable(s, fmt::format("|cot gamma0| = {:.3g} is outside [1e-3, 1e3], where the printed form "
                                         "cancels to fewer digits than the tolerance (docs/theory.md)", c));
  if (alpha > 1e6)
    return not_applicable(s, fmt::format("R/(qT) = {:.3g} > 1e6: the printed form's 1 + alpha cos^2 gamma0 loses "
                                         "digits", alpha));
  const auto closed = hcs_reduced_rates(m, alpha);
  const auto terms = hcs_reduced_rate_terms(m, alpha);
  const auto printed = candidate(m, alpha);
  const double d = std::max(rel_to(printed.trans, closed.trans, largest_term(terms.trans)),
                            rel_to(printed.rot, closed.rot, largest_term(terms.rot)));
  return compared(s, "printed Eq. (18) (a_T)", "closed form (a_T)", printed.trans, closed.trans, d, 1e-11,
                  "both rates, relative to their largest term; the printed form keeps about 13 digits here");
}

namespace {

constexpr StepText text_haff{
    "(18), mu = 0", "smooth spheres cool by Haff's law and keep their spin",
    "mu = 0:  eta = 0,  dT/dtau = -(1-eps^2)/4 T^{3/2},  dR/dtau = 0"};

DerivationStep step_haff(const Material& m, const DerivationOptions& o, int number) {
  DerivationStep s = begin(number, text_haff);
  Material smooth = m;
  smooth.mu = 0;
  const auto r = hcs_reduced_rates(smooth, o.ratio / m.q);
  const double haff = -(1 - m.eps * m.eps) / 4;
  // dR/dtau must vanish: compared with the size of the normal term (or 1 at eps = 1, where that is 0 too).
  const double d = std::max(rel(r.trans, haff), std::abs(r.rot) / std::max(std::abs(haff), 1.0));
  return compared(s, "closed form at mu = 0 (a_T)", "Haff's law -(1-eps^2)/4", r.trans, haff, d, 1e-15,
                  "exact up to rounding (the rotational rate must be 0 as well)");
}

constexpr StepText text_constant_beta{
    "(18), mu = inf", "constant tangential restitution gives the rates of Huthmann & Zippelius (1997)",
    "mu = inf:  eta = eta0 at every angle\n"
    "a_T = -(1-eps^2)/4 + eta0^2 (1+alpha) - eta0\n"
    "a_R = eta0^2 (1+alpha)/q - eta0 alpha"};

DerivationStep step_constant_beta(const Material& m, const DerivationOptions& o, int number) {
  DerivationStep s = begin(number, text_constant_beta);
  Material inf = m;
  inf.mu = infinity;
  const double alpha = o.ratio / m.q, e = eta0(m);
  const auto r = hcs_reduced_rates(inf, alpha);
  const auto terms = hcs_reduced_rate_terms(inf, alpha);
  const double aT = -(1 - m.eps * m.eps) / 4 + e * e * (1 + alpha) - e;
  const double aR = e * e * (1 + alpha) / m.q - e * alpha;
  const double d = std::max(rel_to(r.trans, aT, largest_term(terms.trans)), rel_to(r.rot, aR, largest_term(terms.rot)));
  return compared(s, "closed form at mu = inf (a_T)", "published constant-beta rates (a_T)", r.trans, aT, d, 1e-13,
                  "both rates, relative to their largest term: rounding");
}

// ---- 4. Small mu ------------------------------------------------------------------------------------------------

constexpr double small_delta = 1e-6;

// The material with friction chosen so that delta = pi - gamma0 = 1e-6: where the expansion is tested.
Material at_small_delta(const Material& m) {
  Material s = m;
  s.mu = 2 * eta0(m) * std::tan(small_delta) / (1 + m.eps);  // tan(delta) = 1/|cot gamma0|, Eq. (6)
  return s;
}

constexpr StepText text_eq20{
    "(20)", "to leading order in delta = pi - gamma0 the translational rate is that of smooth spheres",
    "gamma0 = pi - delta\n"
    "(1/nu) dT_tr/dt = -T_tr^{3/2} (1-eps^2)/4 + O(delta)      (20)"};
constexpr StepText text_eq21{
    "(21)", "to leading order in delta the rotational rate is Eq. (21)",
    "(1/nu) dT_rot/dt = -pi delta (1+beta0)/(8(1+q)) T_tr T_rot/sqrt(T_tr + T_rot/q)     (21)\n"
    "reduced: a_R = -K q alpha/sqrt(1+alpha),  K = pi delta (1+beta0)/(8(1+q))"};

DerivationStep step_eq20(const Material& m, int number) {
  DerivationStep s = begin(number, text_eq20);
  const Material sm = at_small_delta(m);
  const double alpha = 10.0;
  const double full = hcs_reduced_rates(sm, alpha).trans, eq20 = small_mu_reduced_rates(sm, alpha).trans;
  // Relative to the scale of the terms at constant beta, (1-eps^2)/4 + eta0: at eps = 1 Eq. (20) is 0.
  const double scale = (1 - m.eps * m.eps) / 4 + eta0(m);
  return compared(s, fmt::format("closed form at delta = 1e-6 (mu = {:.3g}), R/(qT) = 10", sm.mu), "Eq. (20)", full,
                  eq20, rel_to(full, eq20, scale), 10 * small_delta,
                  "the next order is O(delta) = 1e-6, relative to (1-eps^2)/4 + eta0");
}

DerivationStep step_eq21(const Material& m, int number) {
  DerivationStep s = begin(number, text_eq21);
  const Material sm = at_small_delta(m);
  const double alpha = 10.0;  // a rotation-dominated state, where Eq. (21) is the leading term
  const double full = hcs_reduced_rates(sm, alpha).rot, eq21 = small_mu_reduced_rates(sm, alpha).rot;
  return compared(s, fmt::format("closed form at delta = 1e-6 (mu = {:.3g}), R/(qT) = 10", sm.mu), "Eq. (21)", full,
                  eq21, rel(full, eq21), 10 * small_delta, "the next order is O(delta) = 1e-6 relative");
}

constexpr StepText text_eq22{
    "(22)", "sqrt(R) = const + C/tau solves Eqs. (20)-(21) at late times",
    "T = 64/((1-eps^2)^2 tau^2) at late times (Haff),  R -> const >> q T\n"
    "d sqrt(R)/dtau = -(K sqrt(q)/2) T  =>  sqrt(R) = const + C/tau\n"
    "C = 32 K sqrt(q)/(1-eps^2)^2 = 4 (1+beta0) pi delta sqrt(q)/((1-eps^2)^2 (1+q))     (22)"};

DerivationStep step_eq22(const Material& m, int number) {
  DerivationStep s = begin(number, text_eq22);
  if (m.eps == 1)
    return not_applicable(s, "eps = 1: T does not cool, so there is no late-time plateau (Eq. (22) divides by 1-eps^2)");
  const double tau_haff = 8 / (1 - m.eps * m.eps);
  const double tau = 1e8 * tau_haff, T = haff_temperature(m.eps, 1.0, tau), R = 1.0;
  // -tau^2 d sqrt(R)/dtau with dR/dtau from Eq. (21) on Haff's law, Eq. (20).
  const double dR = std::pow(T, 1.5) * small_mu_reduced_rates(m, R / (m.q * T)).rot;
  const double a = -tau * tau * dR / (2 * std::sqrt(R));
  const double b = small_mu_plateau_coefficient(m);
  return compared(s, "-tau^2 d sqrt(R)/dtau from Eqs. (20), (21) at tau = 1e8 Haff times, R = 1", "C of Eq. (22)", a,
                  b, rel(a, b), 1e-6, "the neglected terms are O(1/tau) = 1e-8 (Haff times) and O(qT/R)");
}

// ---- 5. The constant-ratio ansatz --------------------------------------------------------------------------------

constexpr StepText text_f_from_rates{
    "(23)", "f(x) of Eq. (23) is the flow of k = R/T: f = 2 (k a_T - a_R)/k",
    "dk/dtau = T^{1/2} (a_R - k a_T) = -(k/2) T^{1/2} f(x),   x = sqrt(1 + k/q)\n"
    "f(x) = 2 eta0^2 x^2/(1 + x^2 cot^2 gamma0) (1 - 1/(q^2 (x^2-1)))\n"
    "     + eta0 (1-q)/q (1/(1 + x^2 cot^2 gamma0) + arctan(x cot gamma0)/(x cot gamma0)) - (1-eps^2)/2     (23)"};

DerivationStep step_f_from_rates(const Material& m, const DerivationOptions& o, int number) {
  DerivationStep s = begin(number, text_f_from_rates);
  const double k = o.ratio, alpha = k / m.q;
  if (k == 0) return not_applicable(s, "R/T = 0: f is singular at x = 1 (Eq. (25)); choose a ratio > 0");
  const AsymptoticFunction f(m);
  const auto r = hcs_reduced_rates(m, alpha);
  const auto t = hcs_reduced_rate_terms(m, alpha);
  const double from_rates = 2 * (k * r.trans - r.rot) / k;
  const double scale = 2 * (k * largest_term(t.trans) + largest_term(t.rot)) / k;
  return compared(s, fmt::format("Eq. (23) at x = sqrt(1 + k/q), k = {}", k), "2 (k a_T - a_R)/k from Eq. (18)",
                  f.f_alpha(alpha), from_rates, rel_to(f.f_alpha(alpha), from_rates, scale), 1e-12,
                  "two independent implementations, relative to the largest term");
}

constexpr StepText text_zero_stationary{
    "(23), zero", "a zero x0 of f is a stationary ratio of Eq. (18): a_R = k a_T at k = q (x0^2 - 1)",
    "f(x0) = 0  <=>  dk/dtau = 0 at k = q (x0^2 - 1)"};

DerivationStep step_zero_stationary(const Material& m, const AsymptoticState& state, int number) {
  DerivationStep s = begin(number, text_zero_stationary);
  if (state.zeros.empty()) return not_applicable(s, "f has no zero here (smooth phase)");
  const double k0 = state.zeros.front().k, a0 = k0 / m.q;
  const auto r = hcs_reduced_rates(m, a0);
  const auto t = hcs_reduced_rate_terms(m, a0);
  const double scale = std::max(largest_term(t.rot), k0 * largest_term(t.trans));
  return compared(s, "a_R at the smallest zero of Eq. (23)", "k a_T there (Eq. (18))", r.rot, k0 * r.trans,
                  rel_to(r.rot, k0 * r.trans, scale), 1e-11, "the zero is found to 1e-15; relative to the largest term");
}

constexpr StepText text_eq25{
    "(25)", "f -> -inf as x -> 1: alpha f -> -2 eta0^2/(q^2 (1 + cot^2 gamma0))",
    "alpha = x^2 - 1 -> 0:   f = -2 eta0^2 (1+alpha)/(q^2 alpha (1 + cot^2 gamma0 (1+alpha))) + O(1)"};

DerivationStep step_eq25(const Material& m, int number) {
  DerivationStep s = begin(number, text_eq25);
  const double c = abs_cot_gamma0(m), e = eta0(m), q = m.q;
  if (m.mu == 0 || !std::isfinite(c))
    return not_applicable(s, "mu = 0: f = -(1-eps^2)/2 is constant, there is no divergence at x = 1");
  const double limit = -2 * e * e / (q * q * (1 + c * c));
  // alpha f - limit is at most alpha times the O(1) terms of f: choose alpha so that this is 1e-7 of the limit.
  const double rest = 2 * e * e + 2 * e * (1 - q) / q + (1 - m.eps * m.eps) / 2 + std::abs(limit);
  const double alpha = 1e-7 * std::abs(limit) / rest;
  if (!(alpha > 1e-300)) return not_applicable(s, "the divergence is too weak to resolve in double (alpha < 1e-300)");
  const AsymptoticFunction f(m);
  const double a = alpha * f.f_alpha(alpha);
  return compared(s, fmt::format("alpha f(alpha) at alpha = {:.3g}", alpha), "-2 eta0^2/(q^2 (1 + cot^2 gamma0))", a,
                  limit, rel(a, limit), 1e-6, "alpha is chosen so that the O(1) terms contribute 1e-7");
}

// The latest time to cool to: tau = 1e140, earlier where T would leave the range of a double (T ~ 4/(a_T tau)^2
// on Haff's law). In the collision clock sigma (d sigma = sqrt(T) dtau) that is still (2/|a_T|) ln(tau |a_T|/2),
// thousands of collision times, so every ratio that relaxes at all has settled.
double latest_time(const Material& m, double k) {
  const double aT = std::max(std::abs(hcs_reduced_rates(m, 0.0).trans), std::abs(hcs_reduced_rates(m, k / m.q).trans));
  return std::min(1e140, 1e135 / std::max(aT, 1e-300));
}

// One output per decade up to tau (the last two a decade apart): the integrator checks for a settled ratio at its
// outputs, and hands over to the closed form from there (two far-apart outputs made it 20 times slower).
std::vector<double> decades_to(double tau) {
  const int n = std::max(2, int(std::ceil(std::log10(tau))) + 1);
  auto t = log_spaced(tau / std::pow(10.0, n - 1), tau, n);
  t.back() = tau;
  return t;
}

// Cooling from (T0, R0) = (1, k_start): R/T at the latest time, and whether it had settled a decade earlier.
struct Relaxation {
  bool settled = false;
  double tau = 0, k_end = 0, k_before = 0, rtol = 1e-10;
  std::string reason;  ///< why the relaxation cannot be posed (the step does not apply)
  std::string failed;  ///< the integration failed on a well-posed problem (the step fails)
};

// How well double precision fixes a stable ratio k0 of Eq. (18). The flow of ln k is -(1/2) T^{1/2} f, so k0 attracts
// at the rate (1/2) alpha0 |df/dalpha| (alpha0 = k0/q) per unit of T^{1/2} tau, while f is a sum of terms of size S
// (those of 2 (k a_T - a_R)/k) that cancel at k0. Rounding of those terms, a few ulps of S, therefore shifts the
// point where the flow stops by delta = 16 u S/(alpha0 |df/dalpha|) relative. Where that is large the ratio is not
// determined in double: at eps = 1, beta0 = 1, q = 1e-12, terms of size 2 cancel to a rate of 4e-12 (delta = 1e-3).
double fixed_point_rounding(const Material& m, double k0) {
  const double alpha = k0 / m.q;
  const auto t = hcs_reduced_rate_terms(m, alpha);
  const double terms = 2 * (k0 * largest_term(t.trans) + largest_term(t.rot)) / k0;
  const double rate = alpha * std::abs(AsymptoticFunction(m).df_dalpha(alpha));
  return 8 * std::numeric_limits<double>::epsilon() * terms / rate;
}

// Ratios whose position double precision fixes to better than this are cooled onto; the integration tolerance is
// widened to 100 times the rounding shift (at most 1e-7), so that the integrator is not asked for digits the rates
// do not have and the settled ratio is recognised and followed in closed form.
constexpr double max_fixed_point_rounding = 1e-9;

Relaxation relax_to(const Material& m, double k0, double k_start) {
  Relaxation r;
  r.tau = latest_time(m, k0);
  const double delta = fixed_point_rounding(m, k0);
  if (!(delta <= max_fixed_point_rounding)) {
    r.reason = fmt::format("the terms of Eq. (18) cancel at R/T = {:.6g} to a relaxation rate so small that their "
                           "rounding alone moves the stable ratio by {:.1e} relative (more than {:.0e}): the ratio is "
                           "not determined in double precision",
                           k0, delta, max_fixed_point_rounding);
    return r;
  }
  // Where T hardly cools once the ratio has settled (eps = 1 and little or no sliding: a_T(k0) ~ 0, possibly below
  // its rounding), cooling to the far times of latest_time() asks for what the rates do not resolve: a ratio
  // followed in closed form from 1e-7 off k0 carries an a_T error of that order, which over tau = 1e135 sends T out
  // of range. The ratio needs only its own relaxation time: 400 e-folds of the collision clock sigma = sqrt(T) tau,
  // at the rate (1/2) alpha0 |df/dalpha| of the flow of ln k, with T = 1/(1 + k0) (energy is conserved there).
  const double rate = 0.5 * (k0 / m.q) * std::abs(AsymptoticFunction(m).df_dalpha(k0 / m.q));
  const double relaxed = 400 / rate * std::sqrt(1 + k0);
  if (std::abs(hcs_reduced_rates(m, k0 / m.q).trans) * relaxed < 1e-2) r.tau = std::min(r.tau, relaxed);
  CoolingOptions co;
  co.rtol = r.rtol = std::clamp(100 * delta, 1e-10, 1e-7);
  co.method = OdeMethod::cvode_bdf;  // the ratio relaxes fast against the Haff clock at small q: stiff
  co.max_steps = 20000;              // a settled ratio takes a few hundred; keeps the walk within seconds
  try {
    const auto curve = cool(m, 1.0, k_start, decades_to(r.tau), co);
    const auto& before = curve.points[curve.points.size() - 2];
    r.k_before = before.R / before.T;
    r.k_end = curve.points.back().R / curve.points.back().T;
  } catch (const InvalidParameter& e) {
    r.reason = std::string("the cooling curve leaves the range of a double: ") + e.what();
    return r;
  } catch (const SolverFailure& e) {
    // The problem was posed within what double precision resolves: a failure here is a failure of the check.
    r.failed = std::string("the integration failed although the ratio is well determined: ") + e.what();
    return r;
  }
  r.settled = rel(r.k_end, r.k_before) <= 1e-8;
  if (!r.settled)
    r.reason = fmt::format("R/T is still moving at tau = {:.3g} ({:.6g} -> {:.6g} over the last decade): it relaxes "
                           "more slowly than a double's range of times allows",
                           r.tau, r.k_before, r.k_end);
  return r;
}

constexpr StepText text_flow_end{
    "(18), (23)", "from R(0) = 0 the cooling equations end on the smallest zero of f (it is stable)",
    "dk/dtau = -(k/2) T^{1/2} f,  f(x -> 1) = -inf:  k grows from 0 until the first zero"};

DerivationStep step_flow_end(const Material& m, const AsymptoticState& state, int number) {
  DerivationStep s = begin(number, text_flow_end);
  if (state.zeros.empty()) return not_applicable(s, "f has no zero here (smooth phase): see the next step");
  const double k0 = state.zeros.front().k;
  const auto r = relax_to(m, k0, 0.0);
  if (!r.failed.empty()) return failed_check(s, r.failed);
  if (!r.settled) return not_applicable(s, r.reason);
  return compared(s, fmt::format("R/T at tau = {:.3g} from Eq. (18) (cool)", r.tau), "smallest zero of Eq. (23)",
                  r.k_end, k0, rel(r.k_end, k0), 1e-6,
                  fmt::format("R/T has settled to 1e-8 over the last decade; integration to {:.0e}", r.rtol));
}

constexpr StepText text_plateau{
    "(18), (23), none", "where f has no zero the rotational energy survives (R reaches a plateau)",
    "f < 0 for all x > 1:  k = R/T grows without bound, dR/dtau -> 0 like Eq. (22)"};

DerivationStep step_plateau(const Material& m, const AsymptoticState& state, int number) {
  DerivationStep s = begin(number, text_plateau);
  if (!state.zeros.empty()) return not_applicable(s, "f has a zero here: the ratio settles (previous step)");
  // From R(0) = 0, unless the material makes no spin at all (mu = 0): then R stays at any R(0), here 1. The late
  // times leave C/tau of Eq. (22) far below the tolerance for every eps < 1.
  const double tau = latest_time(m, 1.0);
  CoolingOptions co;
  co.rtol = 1e-10;
  co.method = OdeMethod::cvode_bdf;  // the ratio relaxes fast against the Haff clock at small q: stiff
  co.max_steps = 20000;              // a settled ratio takes a few hundred; keeps the walk within seconds
  try {
    const auto curve = cool(m, 1.0, m.mu == 0 ? 1.0 : 0.0, decades_to(tau), co);
    const auto &end = curve.points.back(), &before = curve.points[curve.points.size() - 2];
    const double drift = std::abs(end.R / before.R - 1);
    // Near the fold f is close to 0 somewhere and R/T grows only logarithmically: R still falls at the last time
    // a double can reach, but the ratio grows as claimed. (A ratio that stops growing would contradict the claim.)
    if (drift > 1e-6 && end.R / end.T > before.R / before.T * (1 + 1e-6))
      return not_applicable(s, fmt::format("R/T still grows slowly at tau = {:.3g} ({:.4g} -> {:.4g} in a decade, "
                                           "f is close to 0 near a fold): the plateau lies beyond a double's range",
                                           tau, before.R / before.T, end.R / end.T));
    return compared(s, fmt::format("R(tau)/R(tau/10) - 1 at tau = {:.3g} from Eq. (18) (cool)", tau), "0 (plateau)",
                    drift, 0, drift, 1e-6,
                    "R approaches its plateau like 1/tau (Eq. (22)); rtol of the integration 1e-10");
  } catch (const InvalidParameter& e) {
    return not_applicable(s, std::string("the plateau is outside the range of a double: ") + e.what());
  } catch (const SolverFailure& e) {
    return failed_check(s, std::string("the integration failed: ") + e.what());
  }
}

constexpr StepText text_eq24{
    "(24)", "for mu = inf the asymptotic ratio is k = X + sqrt(X^2 + 1)",
    "X = q/(2 eta0^2) ( (1-eps^2)/4 + eta0^2 (1-q^2)/q^2 - eta0 (1-q)/q )     (24)"};

DerivationStep step_eq24(const Material& m, int number) {
  DerivationStep s = begin(number, text_eq24);
  Material inf = m;
  inf.mu = infinity;
  const double k24 = closed_form_ratio_mu_inf(inf);
  const auto r = relax_to(inf, k24, 0.0);
  if (!r.failed.empty()) return failed_check(s, r.failed);
  if (!r.settled) return not_applicable(s, r.reason);
  return compared(s, fmt::format("R/T at tau = {:.3g} from Eq. (18) at mu = inf (cool)", r.tau), "Eq. (24)", r.k_end,
                  k24, rel(r.k_end, k24), 1e-6, "as for the smallest zero");
}

constexpr StepText text_eq26{
    "(26)", "lim f(x) as x -> inf is (1+eps)^2 mu^2/2 - (1-eps^2)/2",
    "f(x) = L + a1/x + O(1/x^2)  =>  2 f(2x) - f(x) = L + O(1/x^2)\n"
    "L = 2 eta0^2/cot^2 gamma0 - (1-eps^2)/2 = (1+eps)^2 mu^2/2 - (1-eps^2)/2     (26)"};

DerivationStep step_eq26(const Material& m, int number) {
  DerivationStep s = begin(number, text_eq26);
  const double c = abs_cot_gamma0(m);
  if (std::isinf(m.mu)) return not_applicable(s, "mu = inf: f grows without bound (L = inf)");
  // x, y = c x and q x all >= 1e6: the 1/x^2 term has a2 = -2 eta0^2 (1/c^4 + 1/(c q)^2).
  const double x = 1e6 * std::max({1.0, 1.0 / c, 1.0 / m.q});
  if (!std::isfinite(2 * x)) return not_applicable(s, "mu so large that the large-x range overflows a double");
  const AsymptoticFunction f(m);
  const double richardson = 2 * f.f(2 * x) - f.f(x);
  const double L = (1 + m.eps) * (1 + m.eps) * m.mu * m.mu / 2 - (1 - m.eps * m.eps) / 2;
  if (!std::isfinite(L)) return not_applicable(s, "mu^2 overflows a double");
  // Relative to the terms of L (their difference cancels at mu2).
  const double scale = std::max((1 + m.eps) * (1 + m.eps) * m.mu * m.mu / 2 + (1 - m.eps * m.eps) / 2, 1e-300);
  return compared(s, fmt::format("2 f(2x) - f(x) at x = {:.3g} (Eq. (23))", x), "Eq. (26)", richardson, L,
                  rel_to(richardson, L, std::max(scale, std::abs(f.f(x)))), 1e-9,
                  "the 1/x term cancels, 1/x^2 <= 1e-12; relative to the terms of L");
}

constexpr StepText text_mu2{
    "(27)", "mu2 = sqrt((1-eps)/(1+eps)) makes the large-x limit vanish",
    "L = 0  <=>  (1+eps)^2 mu^2 = 1 - eps^2  <=>  mu = sqrt((1-eps)/(1+eps)) = mu2     (27)"};

DerivationStep step_mu2(const Material& m, int number) {
  DerivationStep s = begin(number, text_mu2);
  Material at2 = m;
  at2.mu = mu2(m.eps);
  const double L = AsymptoticFunction(at2).limit_large_x();
  const double scale = std::max((1 - m.eps * m.eps) / 2, 1e-300);
  return compared(s, "Eq. (26) at mu = mu2", "0", L, 0, m.eps == 1 ? std::abs(L) : std::abs(L) / scale, 1e-15,
                  "rounding, relative to (1-eps^2)/2");
}

constexpr StepText text_fold{
    "mu1 (fold)", "at mu1 f has a double zero: f = 0 and df/dx = 0",
    "F(y) = (1 + y^2) f,  y = x |cot gamma0|;   F'(y)/y is decreasing in x, so F has one maximum\n"
    "mu1: f = 0 and df/dx = 0 at that maximum (Newton on the two equations)"};

DerivationStep step_fold(const Material& m, const FoldPoint* fold, int number) {
  DerivationStep s = begin(number, text_fold);
  if (m.eps == 1) return not_applicable(s, "eps = 1: mu1 = mu2 = 0, the fold is at x = inf");
  if (!std::isfinite(fold->alpha)) return not_applicable(s, "the fold lies beyond x = 1e16: mu1 = mu2 in double");
  Material at1 = m;
  at1.mu = fold->mu1;
  const AsymptoticFunction f1(at1);
  const double scale = (1 - m.eps * m.eps) / 2;  // the size of the terms of f that cancel at the fold
  const double res = std::max(std::abs(f1.f_alpha(fold->alpha)), std::abs(f1.df_dalpha(fold->alpha)) * fold->alpha) / scale;
  return compared(s, fmt::format("max(|f|, |alpha df/dalpha|)/((1-eps^2)/2) at mu1 = {:.12g}", fold->mu1), "0", res, 0,
                  res, 1e-10, "the fold is solved to 1e-13 in mu; relative to the normal term of f");
}

constexpr StepText text_fold_count{
    "mu1 (count)", "crossing mu1 upwards, f gains two zeros (none below, two above, for mu1 < mu2)",
    "mu < mu1: no zero (smooth);  mu1 < mu < mu2: two zeros (intermediate);  mu > mu2: one (rough)"};

DerivationStep step_fold_count(const Material& m, const FoldPoint* fold, int number) {
  DerivationStep s = begin(number, text_fold_count);
  if (m.eps == 1) return not_applicable(s, "eps = 1: mu1 = mu2 = 0, there is no smooth phase");
  if (!std::isfinite(fold->alpha) || !(fold->mu1 < fold->mu2 * (1 - 1e-9)))
    return not_applicable(s, "mu1 is within 1e-9 of mu2: the intermediate phase is too narrow to probe");
  // Probes 1e-6 either side, inside (0, mu2).
  const double up = std::min(fold->mu1 * (1 + 1e-6), 0.5 * (fold->mu1 + fold->mu2));
  Material below = m, above = m;
  below.mu = fold->mu1 * (1 - 1e-6);
  above.mu = up;
  const double nb = double(asymptotic_state(below).zeros.size()), na = double(asymptotic_state(above).zeros.size());
  return compared(s, "zeros just above mu1 minus zeros just below (mu1 (1 -/+ 1e-6))", "2", na - nb, 2,
                  rel(na - nb, 2), 0, "a count: exact");
}

constexpr StepText text_basin{
    "basin", "in the intermediate phase the rotational energy survives if R(0)/T(0) is above the larger zero",
    "zeros k_s < k_u:  k(0) < k_u  ->  k -> k_s (Haff, constant ratio)\n"
    "                  k(0) > k_u  ->  k -> inf, R -> plateau (the rotational energy survives)"};

}  // namespace

DerivationStep check_basin(const Material& m, const BasinClaim& claim) {
  DerivationStep s = begin(0, text_basin);
  const auto state = asymptotic_state(m);
  if (state.phase != Phase::intermediate || !state.critical_ratio)
    return not_applicable(s, fmt::format("the material is in the {} phase, not the intermediate one", enum_name(state.phase)));
  const double ks = state.zeros.front().k, ku = *state.critical_ratio;
  if (!(2 * ku <= 1e28)) return not_applicable(s, "the larger zero is above 1e28: R(0)/T(0) = 2 k_u is out of range");
  // Below: relaxes onto k_s; above: R/T grows without bound while R levels off.
  const auto low = relax_to(m, ks, 0.5 * ku);
  if (!low.failed.empty()) return failed_check(s, low.failed);
  if (!low.settled) return not_applicable(s, low.reason);
  const double tau = latest_time(m, 2 * ku);
  CoolingOptions co;
  co.rtol = 1e-10;
  co.method = OdeMethod::cvode_bdf;  // the ratio relaxes fast against the Haff clock at small q: stiff
  co.max_steps = 20000;              // a settled ratio takes a few hundred; keeps the walk within seconds
  double survives_high = 0;
  try {
    const auto high = cool(m, 1.0, 2 * ku, decades_to(tau), co);
    const auto &end = high.points.back(), &before = high.points[high.points.size() - 2];
    const bool plateau = std::abs(end.R / before.R - 1) < 1e-6;
    if (!plateau && end.R / end.T > before.R / before.T * (1 + 1e-6))
      return not_applicable(s, fmt::format("from 2 k_u, R/T still grows slowly at tau = {:.3g}: the plateau lies "
                                           "beyond a double's range", tau));
    survives_high = plateau && end.R / end.T > 1e6 * ku;
  } catch (const InvalidParameter& e) {
    return not_applicable(s, std::string("the plateau is outside the range of a double: ") + e.what());
  } catch (const SolverFailure& e) {
    return failed_check(s, std::string("the integration failed: ") + e.what());
  }
  const bool survives_low = !(rel(low.k_end, ks) < 1e-6);
  const double right = double(claim(0.5 * ku, ku) == survives_low) + double(claim(2 * ku, ku) == (survives_high > 0));
  return compared(s, fmt::format("starts (R(0)/T(0) = k_u/2, 2 k_u; k_u = {:.6g}) whose fate the statement predicts", ku),
                  "2 (both)", right, 2, rel(right, 2), 0,
                  "a count: cooled from each start to where the ratio has settled (Eq. (18), cool)");
}

namespace {

// The steps in order: one entry per step, evaluated on demand (so that --step N computes only its own).
struct Context {
  const Material& m;
  const DerivationOptions& o;
  mutable std::optional<RuleResiduals> rule;
  mutable std::optional<AsymptoticState> state;
  mutable std::optional<FoldPoint> fold;
  mutable std::optional<GaussianAverage> average;
  const GaussianAverage& gaussian() const {
    if (!average) average = gaussian_average(m, o);
    return *average;
  }
  const RuleResiduals& residuals() const {
    if (!rule) rule = rule_residuals(m, o.seed);
    return *rule;
  }
  const AsymptoticState& asymptotic() const {
    if (!state) state = asymptotic_state(m);
    return *state;
  }
  const FoldPoint* fold_point() const {
    if (m.eps == 1) return nullptr;
    if (!fold) fold = mu1_fold(m.eps, m.beta0, m.q);
    return &*fold;
  }
};

using StepFunction = DerivationStep (*)(const Context&, int);

const std::string rule_why = "rounding: a few ulps per collision";

constexpr std::array<StepFunction, 25> steps{
    [](const Context& c, int n) {
      DerivationStep s = begin(n, text_restitution);
      const double r = c.residuals().restitution;
      return compared(s, "max |n.g' + eps n.g| and |n x g' + beta n x g| over |g|, raw rule on 2e4 random contacts",
                      "0", r, 0, r, 1e-13, rule_why);
    },
    [](const Context& c, int n) {
      DerivationStep s = begin(n, text_momentum);
      const double r = c.residuals().momentum;
      return compared(s, "largest change of v1 + v2 and of the angular momentum about the contact, relative", "0", r, 0,
                      r, 1e-13, rule_why);
    },
    [](const Context& c, int n) {
      DerivationStep s = begin(n, text_energy);
      const double r = c.residuals().energy;
      return compared(s, "largest |kinetic energy change - formula| over the energy", "0", r, 0, r, 1e-13, rule_why);
    },
    [](const Context& c, int n) { return step_continuity(c.m, n); },
    [](const Context& c, int n) { return step_mc(c.m, c.gaussian(), c.o, n, false); },
    [](const Context& c, int n) { return step_mc(c.m, c.gaussian(), c.o, n, true); },
    [](const Context&, int n) { return step_carnahan_starling(n, true); },
    [](const Context&, int n) { return step_carnahan_starling(n, false); },
    [](const Context& c, int n) { return step_closed_form(c.m, c.o, n); },
    [](const Context& c, int n) {
      DerivationStep s = check_printed_eq18(c.m, c.o.ratio / c.m.q, detail::printed_eq18);
      s.number = n;
      return s;
    },
    [](const Context& c, int n) { return step_haff(c.m, c.o, n); },
    [](const Context& c, int n) { return step_constant_beta(c.m, c.o, n); },
    [](const Context& c, int n) { return step_eq20(c.m, n); },
    [](const Context& c, int n) { return step_eq21(c.m, n); },
    [](const Context& c, int n) { return step_eq22(c.m, n); },
    [](const Context& c, int n) { return step_f_from_rates(c.m, c.o, n); },
    [](const Context& c, int n) { return step_zero_stationary(c.m, c.asymptotic(), n); },
    [](const Context& c, int n) { return step_eq25(c.m, n); },
    [](const Context& c, int n) { return step_flow_end(c.m, c.asymptotic(), n); },
    [](const Context& c, int n) { return step_plateau(c.m, c.asymptotic(), n); },
    [](const Context& c, int n) { return step_eq24(c.m, n); },
    [](const Context& c, int n) { return step_eq26(c.m, n); },
    [](const Context& c, int n) { return step_mu2(c.m, n); },
    [](const Context& c, int n) {
      const FoldPoint* f = c.fold_point();
      return step_fold(c.m, f, n);
    },
    [](const Context& c, int n) {
      const FoldPoint* f = c.fold_point();
      return step_fold_count(c.m, f, n);
    },
};
// The basin of the intermediate phase (step 26) is appended below: it has its own public entry point.
constexpr int basin_step = int(steps.size()) + 1;

void validate_inputs(const Material& m, const DerivationOptions& o) {
  validate(m);
  if (m.beta_min != -1.0)
    throw InvalidParameter("beta_min", "-1 (no floor) for the walk through Eqs. (18)-(27)", m.beta_min);
  if (!(o.ratio >= 0 && o.ratio <= 1e12)) throw InvalidParameter("ratio", "[0, 1e12]", o.ratio);
}

DerivationStep evaluate(const Context& c, int number) {
  if (number == basin_step) {
    DerivationStep s = check_basin(c.m, [](double initial_ratio, double k_unstable) { return initial_ratio > k_unstable; });
    s.number = number;
    return s;
  }
  return steps[std::size_t(number - 1)](c, number);
}

}  // namespace

int derivation_step_count() { return basin_step; }

std::vector<DerivationStep> derivation_walkthrough(const Material& m, const DerivationOptions& o) {
  validate_inputs(m, o);
  const Context c{m, o, {}, {}, {}, {}};
  std::vector<DerivationStep> out;
  for (int k = 1; k <= derivation_step_count(); ++k) out.push_back(evaluate(c, k));
  return out;
}

DerivationStep derivation_step(const Material& m, int number, const DerivationOptions& o) {
  validate_inputs(m, o);
  if (number < 1 || number > derivation_step_count())
    throw InvalidParameter("step", fmt::format("an integer in [1, {}]", derivation_step_count()), double(number));
  const Context c{m, o, {}, {}, {}, {}};
  return evaluate(c, number);
}

}  // namespace roughcool::compare
