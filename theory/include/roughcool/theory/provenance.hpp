#pragma once
// What made an output: program, version, command, parameters, model, method, tolerances, seed. One ordered list of
// (key, value) pairs for every output: "# key: value" lines in CSV headers, "key: value" lines in snapshots and
// reports, the "meta" object of JSON output.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "roughcool/theory/material.hpp"

namespace roughcool {

/// A JSON value for a double that may not be finite (JSON has no inf or nan): inf -> "inf", -inf -> "-inf",
/// nan -> "nan"; finite values stay numbers.
nlohmann::ordered_json json_number(double x);

class Provenance {
 public:
  using Json = nlohmann::ordered_json;

  /// Starts with program: roughcool, version and command.
  static Provenance for_command(std::string_view command);

  /// Sets (or replaces, keeping its place) one field. Doubles that may be infinite go through json_number.
  Provenance& set(const std::string& key, Json value);
  /// eps, mu, beta0, beta_min, q.
  Provenance& material(const Material& m);

  const Json& fields() const { return fields_; }
  /// One "PREFIX key: value" line per field, in order: strings as they are, everything else as JSON (numbers in
  /// their shortest round-trip form).
  std::string lines(std::string_view prefix = "") const;

 private:
  Json fields_ = Json::object();
};

}  // namespace roughcool
