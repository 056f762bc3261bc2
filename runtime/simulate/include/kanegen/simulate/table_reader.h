// kanegen simulate: reading a table of a scenario (or match) file's tree with locations; unknown
// keys are errors, so a misspelt key never passes silently. Every error is a ScenarioError
// "file:line:col: what".
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "kanegen/model.h"
#include "kanegen/simulate/scenario_file.h"

namespace kanegen::simulate::detail {

[[noreturn]] inline void fail(const Location& at, const std::string& what) {
  throw ScenarioError(fmt::format("{}: {}", at.str(), what));
}

class Table {
 public:
  // `where` names the table in messages ("contact 'toe'")
  Table(const Value& v, std::string where) : v_(v), where_(std::move(where)) {
    if (!v.is_table()) fail(v.at, fmt::format("{} must be a table", where_));
  }
  void only(std::initializer_list<const char*> keys) const {
    for (const auto& [k, v] : v_.fields) {
      bool ok = false;
      for (const char* a : keys) ok = ok || k == a;
      if (!ok) fail(v.at, fmt::format("{}: unknown key '{}'", where_, k));
    }
  }
  bool has(const char* key) const { return v_.get(key) != nullptr; }
  const Value* get(const char* key) const { return v_.get(key); }
  const Value& need(const char* key) const {
    const Value* n = v_.get(key);
    if (!n) fail(v_.at, fmt::format("{}: missing '{}'", where_, key));
    return *n;
  }
  double number(const char* key) const { return number_of(need(key), key); }
  double number_or(const char* key, double d) const { return has(key) ? number(key) : d; }
  double number_of(const Value& n, const char* key) const {
    if (!n.is_number()) fail(n.at, fmt::format("{}: '{}' must be a number", where_, key));
    return n.number;
  }
  std::string string(const char* key) const {
    const Value& n = need(key);
    if (n.kind != Value::Kind::string) fail(n.at, fmt::format("{}: '{}' must be a string", where_, key));
    return n.string;
  }
  std::string string_or(const char* key, const std::string& d) const { return has(key) ? string(key) : d; }
  bool boolean_or(const char* key, bool d) const {
    const Value* n = v_.get(key);
    if (!n) return d;
    if (n->kind != Value::Kind::boolean) fail(n->at, fmt::format("{}: '{}' must be true or false", where_, key));
    return n->boolean;
  }
  // a sub-table, named by its dotted path (the root is "scenario")
  Table table(const char* key) const { return Table(need(key), where_ == "scenario" ? key : where_ + "." + key); }
  std::vector<std::string> strings(const char* key) const {
    const Value& n = need(key);
    std::vector<std::string> out;
    if (n.kind == Value::Kind::string) return {n.string};
    if (!n.is_array()) fail(n.at, fmt::format("{}: '{}' must be a list of names", where_, key));
    for (const Value& e : n.items) {
      if (e.kind != Value::Kind::string) fail(e.at, fmt::format("{}: '{}' must be a list of names", where_, key));
      out.push_back(e.string);
    }
    return out;
  }
  std::vector<double> numbers(const char* key) const {
    const Value& n = need(key);
    if (!n.is_array()) fail(n.at, fmt::format("{}: '{}' must be a list of numbers", where_, key));
    std::vector<double> out;
    for (const Value& e : n.items) out.push_back(number_of(e, key));
    return out;
  }
  [[noreturn]] void error(const char* key, const std::string& what) const {
    const Value* n = v_.get(key);
    fail(n ? n->at : v_.at, fmt::format("{}: {}", where_, what));
  }
  const Value& value() const { return v_; }
  const std::string& where() const { return where_; }

 private:
  const Value& v_;
  std::string where_;
};

// a model name looked up in one of its tables; an unknown name is an error at `at`
inline int model_index(const Model& m, const std::vector<std::string>& names, const std::string& name,
                       const char* what, const Location& at) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  fail(at, fmt::format("model '{}' has no {} '{}'", m.name(), what, name));
}

}  // namespace kanegen::simulate::detail
