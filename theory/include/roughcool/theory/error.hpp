#pragma once
// Errors the libraries report to callers. The CLI turns InvalidParameter into one line and exit code 2.
#include <stdexcept>
#include <string>

namespace roughcool {

/// A parameter outside its allowed range (or NaN). `what()` is one line naming both.
class InvalidParameter : public std::invalid_argument {
 public:
  InvalidParameter(std::string name, std::string allowed, double value);
  InvalidParameter(std::string name, std::string allowed, std::string got);
  const std::string& name() const noexcept { return name_; }
  const std::string& allowed() const noexcept { return allowed_; }

 private:
  std::string name_, allowed_;
};

/// Input the caller must fix that is not a single number: a missing, unreadable or corrupt file, an output
/// directory that cannot be written. The CLI reports it in one line with exit code 2, like InvalidParameter.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical method that could not deliver (step-size underflow, too many steps, no convergence).
class SolverFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace roughcool
