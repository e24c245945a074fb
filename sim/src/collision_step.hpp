#pragma once
// One collision of the event-driven engine (private to sim/): the Walton rule of theory (Eqs. (3)-(7), cohesion
// Eq. (31)) in the engine's scaled velocity units, the elastic smooth rule of the equilibration, and the t_c
// model that makes a collision elastic for a sphere that collided less than t_c ago.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine_state.hpp"
#include "particle_math.hpp"
#include "roughcool/sim/simulation.hpp"
#include "roughcool/theory/collision.hpp"

namespace roughcool::sim::detail {

class CollisionStep {
 public:
  explicit CollisionStep(const Params& p)
      : elastic_(CollisionRule::elastic_smooth(p.material.q)), rule_(elastic_), tc_(p.tc), material_(p.material),
        cohesion_(p.cohesion) {
    if (tc_ > 0) tau_last_.assign(p.N, -inf);
  }

  /// Before the switch: the elastic smooth rule. After it: the target material, with cohesion converted for
  /// velocities v_sim = S v_phys.
  void set_rule(bool switched, double S) {
    rule_ = switched ? CollisionRule(material_, cohesion_in_engine_units(cohesion_, S)) : elastic_;
  }
  /// At the switch: no collision before it counts for the t_c model.
  void restart_tc() {
    std::fill(tau_last_.begin(), tau_last_.end(), -inf);
    tc_elastic_ = 0;
  }

  /// Applies the rule to spheres i and j (normal n from j to i, velocities a.v, b.v, spins wi, wj) at physical
  /// time tau() (asked only when the t_c model is on). Returns the change of the kinetic energy.
  template <class Tau>
  double apply(Body& a, Body& b, double* wi, double* wj, std::int32_t i, std::int32_t j, const Vec3& n, Tau&& tau) {
    PairState ps = pack_pair(a.v, b.v, wi, wj);
    const CollisionRule* rule = &rule_;
    if (!tau_last_.empty()) {
      // t_c model: a sphere that collided less than t_c ago collides elastically (eps = 1, beta = -1).
      const double t = tau();
      if (t - tau_last_[i] < tc_ || t - tau_last_[j] < tc_) {
        rule = &elastic_;
        ++tc_elastic_;
      }
      tau_last_[i] = tau_last_[j] = t;
    }
    const CollisionOutcome out = rule->apply(ps, n, 1.0);
    unpack_pair(ps, a.v, b.v, wi, wj);
    return out.energy_change;
  }

  std::uint64_t tc_elastic() const { return tc_elastic_; }
  std::vector<double>& tau_last() { return tau_last_; }  ///< per storage slot; empty without the t_c model
  const std::vector<double>& tau_last() const { return tau_last_; }
  void set_tc_elastic(std::uint64_t n) { tc_elastic_ = n; }
  std::size_t memory_bytes() const { return tau_last_.capacity() * 8; }

 private:
  CollisionRule elastic_, rule_;  // hot: read by every collision
  std::vector<double> tau_last_;
  std::uint64_t tc_elastic_ = 0;
  double tc_ = 0;
  Material material_;
  Cohesion cohesion_;
};

}  // namespace roughcool::sim::detail
