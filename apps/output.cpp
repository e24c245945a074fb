#include "output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/version.hpp"

namespace roughcool::app {

nlohmann::ordered_json json_number(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

Metadata Metadata::for_command(const std::string& command) {
  Metadata m;
  m.set("program", "roughcool").set("version", roughcool::version).set("command", command);
  return m;
}

Metadata& Metadata::material(const Material& m) {
  return set("eps", m.eps).set("mu", json_number(m.mu)).set("beta0", m.beta0).set("beta_min", m.beta_min).set("q", m.q);
}

void write_file_atomically(const std::string& file, const std::string& text) {
  // One implementation for every output: temporary file and rename(2) for regular files, the link's target for
  // a symbolic link, and a plain write into a device or FIFO (which a rename would replace).
  sim::detail::write_file_atomically(file, text);
}

static std::string format_value(const nlohmann::ordered_json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

void write_table(const Metadata& meta, const Table& table, bool as_json, const std::string& file) {
  std::string text;
  if (as_json) {
    nlohmann::ordered_json j;
    j["meta"] = meta.fields;
    j["columns"] = table.columns;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& r : table.rows) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (double x : r) row.push_back(json_number(x));
      rows.push_back(std::move(row));
    }
    j["rows"] = std::move(rows);
    text = j.dump() + "\n";
  } else {
    std::ostringstream s;
    for (const auto& [k, v] : meta.fields.items()) s << "# " << k << ": " << format_value(v) << "\n";
    for (std::size_t i = 0; i < table.columns.size(); ++i) s << (i ? "," : "") << table.columns[i];
    s << "\n";
    for (const auto& r : table.rows) {
      for (std::size_t i = 0; i < r.size(); ++i) s << (i ? "," : "") << fmt::format("{}", r[i]);
      s << "\n";
    }
    text = s.str();
  }
  write_output(file, text);
}

void print_table_summary(const Metadata& meta, const Table& table, const std::string& file) {
  nlohmann::ordered_json result;
  result["file"] = file;
  result["columns"] = table.columns;
  nlohmann::ordered_json last = nlohmann::ordered_json::array();
  if (!table.rows.empty())
    for (double x : table.rows.back()) last.push_back(json_number(x));
  result["final"] = std::move(last);
  print_json(meta, result);
}

std::string json_text(const Metadata& meta, const nlohmann::ordered_json& result) {
  nlohmann::ordered_json j;
  j["meta"] = meta.fields;
  for (const auto& [k, v] : result.items()) j[k] = v;
  return j.dump() + "\n";
}

void print_json(const Metadata& meta, const nlohmann::ordered_json& result) { write_stdout(json_text(meta, result)); }

void write_output(const std::string& file, const std::string& text) {
  if (file.empty())
    write_stdout(text);
  else
    write_file_atomically(file, text);
}

void write_stdout(const std::string& text) {
  std::cout << text << std::flush;
  if (!std::cout) throw InputError("cannot write to standard output");
}

}  // namespace roughcool::app
