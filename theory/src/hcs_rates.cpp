#include "roughcool/theory/hcs_rates.hpp"

#include <cmath>
#include <numbers>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/collision.hpp"  // abs_cot_gamma0, Eq. (6)

namespace roughcool {

namespace detail {

double z_minus_sin_z(double z) {
  // z - sin z = z^3/3! - z^5/5! + ... ; the series converges fast for z <= 1 where the direct form cancels.
  if (std::abs(z) > 1.0) return z - std::sin(z);
  const double z2 = z * z;
  double term = z * z2 / 6.0, sum = term;
  for (int k = 2; k < 30; ++k) {
    term *= -z2 / ((2.0 * k) * (2.0 * k + 1.0));
    sum += term;
    if (std::abs(term) <= 1e-18 * std::abs(sum)) break;
  }
  return sum;
}

}  // namespace detail

namespace {

// One clamp edge of eta(u) = c cot(phi), at tan(phi_edge) = w (w = c / eta_edge). With
// z = 4 arctan(1/w), the sliding integral from the edge to u = 1 is
//   J(w) = int_{u(w)}^1 sqrt(u (1-u)) du = (z - sin z) / 16,
// and what enters the moments is w J(w), u(w) = w^2/(1+w^2) and s(w) = 1 - u(w) = 1/(1+w^2).
struct Edge {
  double u = 0, s = 1, wJ = 0;
};

// The edge from 1/w^2 (finite for mu = inf, where w itself is inf) - avoids inf/inf and overflow of w^2.
Edge edge_from_inv_w2(double inv_w2) {
  Edge e;
  if (inv_w2 == 0.0) {  // w = inf: sticking everywhere, no sliding range
    e.u = 1.0;
    e.s = 0.0;
    e.wJ = 0.0;
    return e;
  }
  if (std::isinf(inv_w2)) {  // w = 0: sliding everywhere (wJ -> 0 like w pi/8)
    e.u = 0.0;
    e.s = 1.0;
    e.wJ = 0.0;
    return e;
  }
  const double inv_w = std::sqrt(inv_w2);
  e.u = 1.0 / (1.0 + inv_w2);
  e.s = inv_w2 / (1.0 + inv_w2);
  const double z = 4.0 * std::atan(inv_w);
  e.wJ = detail::z_minus_sin_z(z) / (16.0 * inv_w);
  return e;
}

// The edge at |cot| sqrt(1+alpha) = 1/w. cot^2 (1+alpha) overflows for mu -> 0 (|cot gamma0| ~ 1/mu up to 1e300):
// then u = 0 and s = 1 to all digits, and w J = (z - sin z)/(16/w) is formed from 1/w itself, not from its square.
Edge edge_at(double cot, double cot_sq, double one_a) {
  const double inv_w2 = cot_sq * one_a;
  if (std::isfinite(inv_w2) || std::isinf(cot)) return edge_from_inv_w2(inv_w2);
  const double inv_w = cot * std::sqrt(one_a);
  Edge e;
  e.u = 0.0;
  e.s = 1.0;
  e.wJ = std::isinf(inv_w) ? 0.0 : detail::z_minus_sin_z(4.0 * std::atan(inv_w)) / (16.0 * inv_w);
  return e;
}


}  // namespace

ReducedRateFunction::ReducedRateFunction(const Material& m)
    : m_(m), e0_(eta0(m)), emin_(eta_min(m)), normal_(-0.25 * (1.0 - m.eps * m.eps)) {
  validate(m);
  cot0_ = abs_cot_gamma0(m);
  cot0_sq_ = cot0_ * cot0_;
  cotmin_ = std::isinf(m.mu) ? 0.0 : 2.0 * emin_ / ((1.0 + m.eps) * m.mu);
  cotmin_sq_ = cotmin_ * cotmin_;
}

ReducedRateTerms ReducedRateFunction::terms(double alpha) const {
  validate_alpha(alpha);
  const double one_a = 1.0 + alpha;
  // eta(u) = clamp(c cot(phi), eta_min, eta0), c = (1+eps) mu / (2 sqrt(1+alpha)): sticking for u < u0,
  // sliding between, floor for u > u1. 1/w0^2 = (eta0/c)^2 = cot^2(gamma0) (1+alpha).
  const Edge stick = edge_at(cot0_, cot0_sq_, one_a);
  Edge floor;  // default: no floor (u1 = 1, s1 = 0)
  floor.u = 1.0;
  floor.s = 0.0;
  if (emin_ > 0.0) floor = edge_at(cotmin_, cotmin_sq_, one_a);
  // A = eta0 (u0^2/2 + w0 J0) + eta_min ((1 - u1^2)/2 - w1 J1)
  // B = (eta0^2 u0 + eta_min^2 s1) / 2
  const double A = e0_ * (0.5 * stick.u * stick.u + stick.wJ) +
                   (emin_ > 0.0 ? emin_ * (0.5 * floor.s * (1.0 + floor.u) - floor.wJ) : 0.0);
  // (1+alpha) u0 = (1+alpha) / (1 + 1/w0^2): no overflow for alpha up to 1e300
  const double one_a_B = 0.5 * (e0_ * e0_ * one_a * stick.u + emin_ * emin_ * one_a * floor.s);
  ReducedRateTerms t;
  t.trans.normal = normal_;
  t.trans.production = 2.0 * one_a_B;
  t.trans.friction = -2.0 * A;
  t.rot.normal = 0.0;
  t.rot.production = 2.0 * one_a_B / m_.q;
  t.rot.friction = -2.0 * alpha * A;
  return t;
}

ReducedRates ReducedRateFunction::operator()(double alpha) const {
  const auto t = terms(alpha);
  return {t.trans.normal + t.trans.production + t.trans.friction, t.rot.production + t.rot.friction};
}

ReducedRateTerms hcs_reduced_rate_terms(const Material& m, double alpha) { return ReducedRateFunction(m).terms(alpha); }

ReducedRates hcs_reduced_rates(const Material& m, double alpha) { return ReducedRateFunction(m)(alpha); }

void validate_alpha(double alpha) {
  if (!(alpha >= 0.0) || std::isinf(alpha)) throw InvalidParameter("alpha", "[0, inf) (alpha = R/(q T))", alpha);
}

void validate_state(double T, double R) {
  if (!(T >= min_state_temperature && T <= max_state_temperature))
    throw InvalidParameter("T", "[1e-200, 1e200] (T^{3/2} must be a normal double)", T);
  if (!(R >= 0.0 && R <= max_state_temperature))
    throw InvalidParameter("R", "[0, 1e200] (T^{3/2} R/T must be a finite double)", R);
}

HcsRates rates_at_state(const ReducedRates& reduced, double T, double R) {
  validate_state(T, R);
  HcsRates r;
  r.reduced = reduced;
  const double sqrtT = std::sqrt(T);
  r.dT_dtau = T * sqrtT * r.reduced.trans;
  r.dR_dtau = T * sqrtT * r.reduced.rot;
  r.dlnT_dtau = sqrtT * r.reduced.trans;
  // T^{3/2} a_R / R = T^{1/2} a_R / (q alpha), computed without forming T^{3/2}
  r.dlnR_dtau = R > 0.0 ? sqrtT * r.reduced.rot / (R / T)
                        : (r.reduced.rot > 0 ? infinity : (r.reduced.rot < 0 ? -infinity : 0.0));
  return r;
}

HcsRates hcs_rates(const Material& m, double T, double R) {
  validate_state(T, R);
  return rates_at_state(hcs_reduced_rates(m, R / (m.q * T)), T, R);
}

namespace detail {

ReducedRates printed_eq18(const Material& m, double alpha) {
  // gamma0 in [pi/2, pi] from Eq. (6); cot(gamma0) < 0.
  const double cot0 = -abs_cot_gamma0(m);
  const double gamma0 = std::numbers::pi / 2 + std::atan(-cot0);
  const double s0 = std::sin(gamma0), c0 = std::cos(gamma0);
  const double ec = eta0(m) * s0;
  const double d = 1.0 + alpha * c0 * c0;
  const double sq = std::sqrt(1.0 + alpha);
  const double bracket = s0 / d + std::atan(sq * cot0) / (sq * c0);
  ReducedRates r;
  r.trans = -((1.0 - m.eps * m.eps) / 4.0 - ec * ec * (1.0 + alpha) / d + ec / 2.0 * bracket);
  r.rot = ec / (2.0 * m.q) * (2.0 * ec * (1.0 + alpha) / d - m.q * alpha * bracket);
  return r;
}

}  // namespace detail

}  // namespace roughcool
