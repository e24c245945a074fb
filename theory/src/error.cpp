#include "roughcool/theory/error.hpp"

#include <fmt/format.h>

namespace roughcool {

InvalidParameter::InvalidParameter(std::string name, std::string allowed, double value)
    : InvalidParameter(std::move(name), std::move(allowed), fmt::format("{}", value)) {}

InvalidParameter::InvalidParameter(std::string name, std::string allowed, std::string got)
    : std::invalid_argument(fmt::format("{} = {} is out of range: allowed {}", name, got, allowed)),
      name_(std::move(name)),
      allowed_(std::move(allowed)) {}

}  // namespace roughcool
