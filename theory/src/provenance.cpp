#include "roughcool/theory/provenance.hpp"

#include <cmath>

#include "roughcool/version.hpp"

namespace roughcool {

nlohmann::ordered_json json_number(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

Provenance Provenance::for_command(std::string_view command) {
  Provenance p;
  p.set("program", "roughcool").set("version", roughcool::version).set("command", std::string(command));
  return p;
}

Provenance& Provenance::set(const std::string& key, Json value) {
  fields_[key] = std::move(value);
  return *this;
}

Provenance& Provenance::material(const Material& m) {
  return set("eps", m.eps).set("mu", json_number(m.mu)).set("beta0", m.beta0).set("beta_min", m.beta_min).set("q", m.q);
}

std::string Provenance::lines(std::string_view prefix) const {
  std::string text;
  for (const auto& [key, value] : fields_.items()) {
    text += prefix;
    text += key;
    text += ": ";
    text += value.is_string() ? value.get<std::string>() : value.dump();
    text += '\n';
  }
  return text;
}

}  // namespace roughcool
