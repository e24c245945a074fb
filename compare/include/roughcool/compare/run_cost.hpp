#pragma once
// The work of a simulation of the homogeneous cooling state by Eq. (18), for the run budget and for the cost a
// command announces before a run: friction cools a gas of nearly elastic spheres far faster than Haff's law with
// eps alone, which is all the engines themselves can assume.
#include "roughcool/sim/protocol.hpp"
#include "roughcool/theory/material.hpp"

namespace roughcool::compare {

/// Collisions per particle to tau by Eq. (18) from T(0) = 1, R(0) = R0 (hcs_collisions_per_particle).
sim::CollisionEstimate cooling_collision_estimate(const Material& m, double R0 = 0.0);

}  // namespace roughcool::compare
