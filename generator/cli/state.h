// kanegen CLI: values by name for a model (parameters, initial state, inputs)
#pragma once

#include <string>
#include <vector>

#include "kanegen/model.h"

namespace kanegen::cli {

struct State {
  double t = 0;
  std::vector<double> q, u, r, p;
  explicit State(const Model& m)
      : q(m.initial_q()), u(m.initial_u()), r(m.nr(), 0.0), p(m.default_parameters()) {}
};

// "name=value": a parameter, coordinate, speed or input of the model; throws with what is wrong
void set_by_name(const Model& m, State& s, const std::string& assignment);

}  // namespace kanegen::cli
