#pragma once
// Fixtures shared by the unit tests: materials by their parameters and scratch directories in the build tree
// (ctest runs each test in its build directory, so nothing lands in the source tree or a fixed /tmp path).
#include <filesystem>
#include <string>

#include "roughcool/theory/material.hpp"

namespace roughcool::test {

/// A material from its parameters, in the order of the paper's Table (eps, mu, beta0), then beta_min and q.
inline Material make(double eps, double mu, double beta0, double beta_min = -1.0, double q = 0.4) {
  return Material{eps, mu, beta0, beta_min, q};
}

/// An empty directory `name` under the working directory (the build tree), emptied first.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::current_path() / ("roughcool_test_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// A path for a scratch file `name` under the working directory (the build tree), removed first.
inline std::filesystem::path scratch_file(const std::string& name) {
  const auto f = std::filesystem::current_path() / ("roughcool_test_" + name);
  std::filesystem::remove_all(f);
  return f;
}

}  // namespace roughcool::test
