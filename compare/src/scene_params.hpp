#pragma once
// One builder of the engines' parameters from a simulated scene, for the paper driver (paper_figures.cpp) and
// report (report.cpp): the event-driven run of the paper's protocol and DSMC of the same material.
#include <cstdint>
#include <string>
#include <vector>

#include "roughcool/compare/run_cost.hpp"
#include "roughcool/sim/dsmc.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/theory/material.hpp"

namespace roughcool::compare::detail {

/// What a scene's runs are: the material, the event-driven gas (N, phi, t_c) and its run, DSMC's particles.
struct SceneSpec {
  Material material;
  std::size_t N = 3250;
  double phi = 0.012625;
  double tc = 0;
  std::uint64_t seed = 1;
  double tau_max = 1e4;
  std::vector<double> snapshot_tau;  ///< increasing, the last one tau_max
  std::size_t dsmc_N = 20000;
};

inline sim::Params md_params(const SceneSpec& s) {
  sim::Params p;
  p.N = s.N;
  p.phi = s.phi;
  p.material = s.material;
  p.tc = s.tc;
  p.seed = s.seed;
  return p;
}

/// The run to tau_max with the snapshots of the scene into dir, without checkpoints.
inline sim::RunOptions md_options(const SceneSpec& s, const std::string& dir) {
  sim::RunOptions o;
  o.tau_max = s.tau_max;
  o.snapshot_tau = s.snapshot_tau;
  o.dir = dir;
  o.checkpoints = false;
  o.cost = cooling_collision_estimate(s.material);
  return o;
}

inline sim::DsmcParams dsmc_params(const SceneSpec& s) {
  sim::DsmcParams p;
  p.N = s.dsmc_N;
  p.material = s.material;
  p.seed = s.seed;
  return p;
}

}  // namespace roughcool::compare::detail
