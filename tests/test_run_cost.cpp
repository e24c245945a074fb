// Tests of compare/run_cost.hpp: the work a run's budget and announcement assume, against the collisions a DSMC
// run of the same state actually makes (an independent route: the simulation counts them).
#include "roughcool/compare/run_cost.hpp"

#include <catch2/catch.hpp>

#include "roughcool/sim/dsmc.hpp"

using namespace roughcool;

TEST_CASE("run cost: Eq. (18) predicts the collisions DSMC makes, where Haff's law with eps alone does not") {
  // Nearly elastic rough spheres cool by friction: Haff's law at eps = 0.99 overestimates the work several times.
  for (const Material m : {Material{0.99, 0.5, 0.5, -1, 0.4}, Material{0.9, 0.5, 0.5, -1, 0.4}}) {
    sim::DsmcParams p;
    p.N = 4000;
    p.material = m;
    p.seed = 5;
    sim::Dsmc d(p);
    const double tau = 1e3;
    d.run_to_tau(tau);
    const double measured = 2.0 * static_cast<double>(d.collisions()) / static_cast<double>(p.N);
    const double predicted = compare::cooling_collision_estimate(m).per_particle(tau);
    INFO("eps " << m.eps << ": measured " << measured << " per particle, Eq. (18) " << predicted << ", Haff "
                << sim::haff_collisions_per_particle(m.eps, tau));
    // Statistics: ~1e5 collisions in all, 0.3 % relative; the Gaussian closure is about 1 % off in T (docs/dsmc.md).
    CHECK(measured == Approx(predicted).epsilon(0.03));
    if (m.eps == 0.99) CHECK(sim::haff_collisions_per_particle(m.eps, tau) > 2 * measured);
  }
}
