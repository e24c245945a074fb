#pragma once
// The short event-driven runs whose checkpoints seed the checkpoint fuzz target (make_corpus.cpp writes them,
// fuzz_checkpoint.cpp resumes them): the resumed run must agree with the writer on every parameter.
#include "roughcool/sim/run.hpp"

namespace roughcool::fuzz {

/// N = 8 spheres; with the t_c model the checkpoint holds one more array (each sphere's last collision time).
inline sim::Params checkpoint_params(bool tc_model) {
  sim::Params p;
  p.N = 8;
  p.phi = 0.01;
  p.material = {0.9, 0.5, 0.5, -1.0, 0.4};
  p.tc = tc_model ? 1e-3 : 0.0;
  p.equilibration = 10;
  p.epoch = 1;
  p.seed = 7;
  return p;
}

inline sim::RunOptions checkpoint_options(const std::string& dir) {
  sim::RunOptions o;
  o.dir = dir;
  o.tau_max = 8.0;
  o.points_per_decade = 2;
  o.tau_first = 0.1;
  return o;
}

}  // namespace roughcool::fuzz
