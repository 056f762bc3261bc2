#include "state.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "kanegen/gen/constraints.h"

namespace kanegen::cli {

std::pair<std::string, double> name_and_number(const std::string& option, const std::string& arg, const std::string& kind,
                                               bool finite_only) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) throw std::runtime_error(fmt::format("{} '{}': expected name=value", option, arg));
  const std::string text = arg.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || (finite_only && !std::isfinite(v)))
    throw std::runtime_error(fmt::format("{} '{}': '{}' is not {}", option, arg, text, kind));
  return {arg.substr(0, eq), v};
}

void set_by_name(const Model& m, State& s, const std::string& a) {
  const auto [name, v] = name_and_number("--set", a, "a number");
  if (int i = m.parameter_index(name); i >= 0) {
    s.p[i] = v;
  } else if (int i = m.q_index(name); i >= 0) {
    s.q[i] = v;
  } else if (int i = m.u_index(name); i >= 0) {
    s.u[i] = v;
  } else if (int i = m.input_index(name); i >= 0) {
    s.r[i] = v;
  } else {
    throw std::runtime_error(fmt::format("--set '{}': model '{}' has no parameter, coordinate, speed or input '{}'", a,
                                         m.name(), name));
  }
}

std::pair<int, signal::LinearSeries> input_series(const Model& m, const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw std::runtime_error(fmt::format("--input '{}': expected name=FILE.csv or name=FILE.csv:column", arg));
  const std::string name = arg.substr(0, eq), spec = arg.substr(eq + 1);
  const int i = m.input_index(name);
  if (i < 0) throw std::runtime_error(fmt::format("--input '{}': model '{}' has no input '{}'", arg, m.name(), name));
  // FILE.csv:column, unless what follows the last ':' is part of the path
  std::string file = spec, column = name;
  if (auto colon = spec.rfind(':'); colon != std::string::npos && spec.find('/', colon) == std::string::npos) {
    file = spec.substr(0, colon);
    column = spec.substr(colon + 1);
  }
  const signal::CsvTable table = signal::read_csv_table(file);
  return {i, signal::LinearSeries::from_column(table, column)};
}

void solve_dependent_coordinates(const gen::GeneratedModel& g, State& s) {
  if (g.equations.configuration_constraints.empty()) return;
  std::vector<GiNaC::numeric> q, p;
  for (double x : s.q) q.push_back(x);
  for (double x : s.p) p.push_back(x);
  std::vector<GiNaC::numeric> solved = gen::solve_configuration(g.system, g.equations, q, s.t, p);
  for (size_t i = 0; i < s.q.size(); ++i) s.q[i] = solved[i].to_double();
}

void read_json_section(const nlohmann::json& j, const std::string& file, const char* key,
                       const std::vector<std::string>& table, std::vector<double>& out, const char* what,
                       const std::string& note) {
  if (!j.contains(key)) return;
  const auto& sec = j.at(key);
  if (!sec.is_object()) throw std::runtime_error(fmt::format("{}: \"{}\" must be an object of name: value", file, key));
  for (auto it = sec.begin(); it != sec.end(); ++it) {
    auto pos = std::find(table.begin(), table.end(), it.key());
    if (pos == table.end())
      throw std::runtime_error(fmt::format("{}: \"{}\": the model has no {} '{}'{}", file, key, what, it.key(), note));
    if (!it.value().is_number())
      throw std::runtime_error(fmt::format("{}: \"{}\".\"{}\" must be a number", file, key, it.key()));
    out[pos - table.begin()] = it.value().get<double>();
  }
}

}  // namespace kanegen::cli
