#pragma once
// Every file and JSON object records what made it: parameters, model, method, tolerances, seed, version.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "roughcool/theory/material.hpp"

namespace roughcool::app {

/// Ordered metadata (key, value as JSON). Written as '# key: value' lines in CSV and as "meta" in JSON.
struct Metadata {
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();
  Metadata& set(const std::string& key, nlohmann::ordered_json value) {
    fields[key] = std::move(value);
    return *this;
  }
  /// Starts with the program, version, command and the material.
  static Metadata for_command(const std::string& command);
  Metadata& material(const Material& m);
};

/// A numeric table: named columns, rows of doubles.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

/// Writes a table as CSV (metadata as leading '#' lines, one header row) or as a JSON object.
/// With a file name the text goes to FILE.tmp and is renamed into place, so nothing half-written is left.
void write_table(const Metadata& meta, const Table& table, bool as_json, const std::string& file);
/// One JSON object {"meta": ..., key: value ...} and a newline.
std::string json_text(const Metadata& meta, const nlohmann::ordered_json& result);
/// Writes text to FILE atomically, or to standard output when FILE is empty.
void write_output(const std::string& file, const std::string& text);
/// Prints one JSON object {"meta": ..., key: value ...} on stdout.
void print_json(const Metadata& meta, const nlohmann::ordered_json& result);
/// --json of the simulation commands: {"meta", "file", "columns", "final": last row} on stdout.
void print_table_summary(const Metadata& meta, const Table& table, const std::string& file);
/// Writes text to a file through a temporary file and rename(2).
void write_file_atomically(const std::string& file, const std::string& text);
/// Writes to standard output and flushes; InputError if that fails (a full disk, a closed descriptor).
void write_stdout(const std::string& text);
/// JSON number that survives non-finite values (inf -> "inf").
nlohmann::ordered_json json_number(double x);

}  // namespace roughcool::app
