#pragma once
// A step-by-step, numerically checked walk through the derivation of the HCS equations: from the collision rule,
// Eqs. (1)-(7), through the Gaussian average of the appendix to Eq. (18), the small-mu expansion (20)-(21), the
// asymptotic ratio (23)-(24) and the phase boundaries (26)-(27) and mu1. Each step computes the same quantity by two
// independent routes and states the tolerance and why. `roughcool derive` prints it; tests require every step.
#include <cstdint>
#include <string>
#include <vector>

#include "roughcool/theory/material.hpp"

namespace roughcool::compare {

struct DerivationStep {
  std::string equations;   ///< paper equation numbers, e.g. "(1), (2)"
  std::string claim;       ///< what the step establishes
  std::string route_a;     ///< how value_a was computed
  std::string route_b;     ///< how value_b was computed
  double value_a = 0, value_b = 0;
  double discrepancy = 0;  ///< as defined by the step (relative, in units of a standard error, ...)
  double tolerance = 0;
  std::string why;         ///< why the tolerance is what it is
  bool passed = false;
};

struct DerivationOptions {
  double ratio = 0.3;                  ///< R/T of the state at which rates are compared
  std::uint64_t samples = 400'000;     ///< Monte Carlo pairs
  std::uint64_t seed = 1;
};

/// All steps for one material (beta_min must be -1: Eqs. (18)-(27) have no floor; the floor is covered by the
/// quadrature and Monte Carlo checks of the test suite).
std::vector<DerivationStep> derivation_walkthrough(const Material& m, const DerivationOptions& o = {});

}  // namespace roughcool::compare
