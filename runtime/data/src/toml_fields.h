// Reading TOML files with toml++ (the project's TOML library) and placing every error at
// "file:line:col: what". Internal to kanegen_data.
#ifndef KANEGEN_DATA_TOML_FIELDS_H
#define KANEGEN_DATA_TOML_FIELDS_H

#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "kanegen/data/channel_table.h"

namespace kanegen::data::toml_fields {

[[noreturn]] inline void fail(const std::string& file, const toml::source_region& where, const std::string& what) {
  throw DataError(file + ":" + std::to_string(where.begin.line) + ":" + std::to_string(where.begin.column) + ": " + what);
}

// the parsed file; syntax errors become DataError at toml++'s position
inline toml::table load(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    fail(path, e.source(), std::string(e.description()));
  } catch (const std::exception& e) {
    throw DataError(path + ": cannot read: " + e.what());
  }
}

// t[key] as a string; nullopt when absent and not required
inline std::optional<std::string> string_of(const std::string& file, const toml::table& t, const std::string& key,
                                            bool required) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(file, t.source(), "missing key '" + key + "' (a string)");
    return std::nullopt;
  }
  if (!n->is_string()) fail(file, n->source(), "'" + key + "' should be a string");
  return n->as_string()->get();
}

// a node holding a number (integer or float) as a double
inline double number_of(const std::string& file, const toml::node& n, const std::string& what) {
  if (n.is_floating_point()) return n.as_floating_point()->get();
  if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
  fail(file, n.source(), what + " should be a number");
}

// t[key] as a double; nullopt when absent and not required
inline std::optional<double> number_of(const std::string& file, const toml::table& t, const std::string& key,
                                       bool required) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(file, t.source(), "missing key '" + key + "' (a number)");
    return std::nullopt;
  }
  return number_of(file, *n, "'" + key + "'");
}

// t[key] as an array of strings (absent: empty)
inline std::vector<std::string> strings_of(const std::string& file, const toml::table& t, const std::string& key) {
  std::vector<std::string> out;
  const toml::node* n = t.get(key);
  if (!n) return out;
  if (n->is_string()) return {n->as_string()->get()};
  if (!n->is_array()) fail(file, n->source(), "'" + key + "' should be an array of strings");
  for (const auto& e : *n->as_array()) {
    if (!e.is_string()) fail(file, e.source(), "'" + key + "' should hold only strings");
    out.push_back(e.as_string()->get());
  }
  return out;
}

// an error when t has a key outside `known`, so that a misspelt key is not ignored
inline void only_keys(const std::string& file, const toml::table& t, const std::vector<std::string>& known) {
  for (const auto& [k, v] : t) {
    bool ok = false;
    for (const auto& name : known) ok = ok || k.str() == name;
    if (!ok) {
      std::string list;
      for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
      fail(file, v.source(), "unknown key '" + std::string(k.str()) + "' (expected: " + list + ")");
    }
  }
}

}  // namespace kanegen::data::toml_fields

#endif
