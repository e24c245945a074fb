#include "roughcool/compare/run_cost.hpp"

#include <fmt/format.h>

#include "roughcool/theory/cooling.hpp"

namespace roughcool::compare {

sim::CollisionEstimate cooling_collision_estimate(const Material& m, double R0) {
  return {[m, R0](double tau) { return hcs_collisions_per_particle(m, 1.0, R0, tau); },
          fmt::format("Eq. (18) at eps = {}, mu = {}, beta0 = {}", m.eps, m.mu, m.beta0)};
}

}  // namespace roughcool::compare
