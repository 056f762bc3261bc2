// the thesis scenarios (examples/thesis/drop_jump*.toml) resolved against the built-in models, for
// the simulate tests
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drop_jump_compliant.h"
#include "drop_jump_pin.h"
#include "kanegen/simulate/simulation.h"

namespace kanegen::simulate::testing {

inline const std::string kThesis = KANEGEN_THESIS_EXAMPLES;

// a scenario file, its model and the resolved simulation (not movable: the simulation points at
// the model)
struct Scenario {
  Model model;
  ScenarioFile file;
  Simulation sim;
  Scenario(const kanegen_model_abi* abi, const std::string& path, const std::vector<std::string>& sets = {})
      : model(abi), file(ScenarioFile::load(path)) {
    for (const auto& a : sets) file.set(a);
    sim = resolve_simulation(file, model);
  }
  Scenario(const Scenario&) = delete;
  void resolve() { sim = resolve_simulation(file, model); }
};

inline std::unique_ptr<Scenario> compliant(const std::vector<std::string>& sets = {}) {
  return std::make_unique<Scenario>(kanegen_model_drop_jump_compliant(), kThesis + "/drop_jump.toml", sets);
}
inline std::unique_ptr<Scenario> pin(const std::vector<std::string>& sets = {}) {
  return std::make_unique<Scenario>(kanegen_model_drop_jump_pin(), kThesis + "/drop_jump_pin.toml", sets);
}

// the initial state raised by `lift` (m) through the vertical root coordinate
inline ModelState lifted(const Simulation& s, double lift) {
  ModelState st = initial_state(s);
  st.q[s.initial.vertical_coordinate] += lift;
  return st;
}

// the state vector of a SimulationRhs at (q, u), SEC states from init_sec
inline std::vector<double> state_vector(SimulationRhs& rhs, const Model& m, const ModelState& st, double t) {
  std::vector<double> y(rhs.size(), 0.0);
  std::copy(st.q.begin(), st.q.end(), y.begin());
  std::copy(st.u.begin(), st.u.end(), y.begin() + m.nq());
  rhs.init_sec(t, y.data());
  return y;
}

inline std::size_t column(const SimulationResult& r, const std::string& n) {
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    if (r.columns[i] == n) return i;
  throw std::out_of_range("no column " + n);
}

}  // namespace kanegen::simulate::testing
