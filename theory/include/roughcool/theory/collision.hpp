#pragma once
// The Walton collision rule, Eqs. (3)-(7) and (31) of Herbst, Huthmann & Zippelius (2000).
// This is the only implementation of the rule: the theory's Monte Carlo checks and the simulator both call it.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <algorithm>
#include <cmath>

#include "roughcool/theory/material.hpp"

namespace roughcool {

using Vec3 = Eigen::Vector3d;

/// Cohesion, Eq. (31). The sliding law becomes |Dv_t| = mu (|Dv_n| + F0 Dt / m) with the Hertz contact time
/// Dt = Dt1 |g_n|^(-1/5); we write kappa = 2 F0 Dt1 / m, so that
///   beta*(gamma) = -1 + (1+q)/q mu [ (1+eps) |g_n| + kappa |g_n|^(-1/5) ] / |g_t|.
/// kappa carries units of velocity^(6/5) in the units of the velocities passed to apply(); kappa = 0 is Coulomb.
struct Cohesion {
  double kappa = 0.0;
};
/// InvalidParameter "cohesion" unless kappa is finite and >= 0.
void validate(const Cohesion& c);

/// Velocities and angular velocities of a colliding pair. Spheres have diameter a and mass 1.
struct PairState {
  Vec3 v1, v2, w1, w2;
};

/// What a collision did: the tangential restitution used, whether the contact slid, and the energy change.
struct CollisionOutcome {
  double beta = 0;          ///< tangential restitution applied
  double eta = 0;           ///< eta = q (1 + beta) / (2 (1 + q))
  bool sliding = false;     ///< Coulomb (or floor) branch rather than sticking with beta0
  double g_n = 0;           ///< n . g before the collision (< 0 when approaching)
  double g_t = 0;           ///< |g_t| before the collision
  double energy_change = 0; ///< total kinetic energy after minus before (<= 0), from the closed formula
};

/// |cot gamma0| of Eq. (6): the sliding/sticking boundary. 0 for mu = inf, inf for mu = 0.
inline double abs_cot_gamma0(const Material& m) {
  if (std::isinf(m.mu)) return 0.0;
  return 2.0 * eta0(m) / ((1.0 + m.eps) * m.mu);
}

/// Contact-point relative velocity g = v12 + (a/2) n x (w1 + w2).
inline Vec3 contact_velocity(const PairState& p, const Vec3& n, double a) {
  return (p.v1 - p.v2) + 0.5 * a * n.cross(p.w1 + p.w2);
}

/// The Walton rule for one material. Cheap to copy; all members are derived once in the constructor.
class CollisionRule {
 public:
  explicit CollisionRule(const Material& m, Cohesion c = {});

  /// The elastic smooth rule (eps = 1, beta = -1): the paper's equilibration and the t_c fallback.
  static CollisionRule elastic_smooth(double q = 0.4);

  const Material& material() const noexcept { return m_; }
  const Cohesion& cohesion() const noexcept { return c_; }

  /// eta for a contact with normal speed |g_n| and tangential speed |g_t|: Eq. (7) with the floor and Eq. (31).
  double eta(double gn_abs, double gt_abs) const noexcept {
    if (!(gt_abs > 0.0) || mu_is_inf_) return eta0_;  // no tangential motion, or constant beta0
    double slide = half_mu_ * ((1.0 + m_.eps) * gn_abs + cohesion_term(gn_abs)) / gt_abs;
    return std::clamp(slide, eta_min_, eta0_);
  }
  /// beta(gamma) of Eq. (7) with the floor, for an impact angle gamma in [pi/2, pi] (no cohesion).
  double beta_at_angle(double gamma) const noexcept;

  /// What a collision does to p, without applying it: v1 += dv, v2 -= dv, w1 += dw, w2 += dw. The increments
  /// themselves keep their digits where adding them to much larger velocities would round them away (a spin
  /// 1e20 times the velocities), which is what energy bookkeeping needs.
  struct Impulse {
    Vec3 dv, dw;
    CollisionOutcome outcome;
  };
  Impulse impulse(const PairState& p, const Vec3& n, double a = 1.0) const noexcept {
    const Vec3 g = contact_velocity(p, n, a);
    const double gn = n.dot(g);
    const Vec3 gt = g - gn * n;
    const double gt_abs = gt.norm();
    const double e = eta(-gn, gt_abs);
    Impulse im;
    im.dv = (-0.5 * (1.0 + m_.eps) * gn) * n - e * gt;
    im.dw = (2.0 * e / (m_.q * a)) * n.cross(gt);
    CollisionOutcome& out = im.outcome;
    out.eta = e;
    out.beta = beta_of_eta(e, m_.q);
    out.sliding = e < eta0_;
    out.g_n = gn;
    out.g_t = gt_abs;
    out.energy_change = energy_change(gn, gt_abs, out.beta);
    return im;
  }

  /// Applies the collision to p with unit normal n pointing from sphere 2 to sphere 1, diameter a.
  /// Callers collide only approaching pairs (n . g < 0).
  CollisionOutcome apply(PairState& p, const Vec3& n, double a = 1.0) const noexcept {
    const Impulse im = impulse(p, n, a);
    p.v1 += im.dv;
    p.v2 -= im.dv;
    p.w1 += im.dw;
    p.w2 += im.dw;
    return im.outcome;
  }

  /// Energy lost per collision (mass 1): -(1/4) [ (1-eps^2) g_n^2 + q/(1+q) (1-beta^2) |g_t|^2 ].
  double energy_change(double gn, double gt_abs, double beta) const noexcept {
    return -0.25 * ((1.0 - m_.eps * m_.eps) * gn * gn + m_.q / (1.0 + m_.q) * (1.0 - beta * beta) * gt_abs * gt_abs);
  }

 private:
  double cohesion_term(double gn_abs) const noexcept {
    return c_.kappa > 0.0 ? c_.kappa * std::pow(gn_abs, -0.2) : 0.0;
  }
  Material m_;
  Cohesion c_;
  double eta0_, eta_min_, half_mu_;
  bool mu_is_inf_;
};

}  // namespace roughcool
