// kanegen CLI: values by name for a model (parameters, initial state, inputs)
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "kanegen/gen/pipeline.h"
#include "kanegen/model.h"
#include "kanegen/signal/linear_series.h"

namespace kanegen::cli {

struct State {
  double t = 0;
  std::vector<double> q, u, r, p;
  explicit State(const Model& m)
      : q(m.initial_q()), u(m.initial_u()), r(m.nr(), 0.0), p(m.default_parameters()) {}
};

// "name=value": a parameter, coordinate, speed or input of the model; throws with what is wrong
void set_by_name(const Model& m, State& s, const std::string& assignment);

// the dependent coordinates of s.q solved from the model's configuration constraints at s.p (the
// values set are the first guess); nothing without them. Throws std::runtime_error when there
// is no solution near the values set.
void solve_dependent_coordinates(const gen::GeneratedModel& g, State& s);

// "name=number" given to a command-line option (e.g. "--set"); throws "OPTION 'ARG': expected
// name=value", or "OPTION 'ARG': 'TEXT' is not KIND" for a number that is not one (or is not
// finite, with finite_only)
std::pair<std::string, double> name_and_number(const std::string& option, const std::string& arg, const std::string& kind,
                                               bool finite_only = false);

// "name=FILE.csv[:column]" given to --input: the model input `name` over time, the file's column
// (default: the one named like the input) linear between rows; its index and series. Throws with
// what is wrong, the file's own errors as "file:line: what".
std::pair<int, signal::LinearSeries> input_series(const Model& m, const std::string& arg);

// the numbers of one section of a JSON state file (`{"q": {"q1": 0.1}, "u": {...}, ...}`) into
// out by name: table the names out is indexed by, what their kind ("coordinate", ...), note
// appended to the message for a name not in table. Nothing without the section; throws
// "FILE: ..." for a section that is not an object, an unknown name or a value that is no number
void read_json_section(const nlohmann::json& j, const std::string& file, const char* key,
                       const std::vector<std::string>& table, std::vector<double>& out, const char* what,
                       const std::string& note = "");

}  // namespace kanegen::cli
