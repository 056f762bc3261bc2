// kanegen simulate: summary.json and timeseries.csv of a simulation, written atomically
#include <cmath>

#include <nlohmann/json.hpp>

#include "kanegen/atomic_file.h"
#include "kanegen/csv.h"
#include "kanegen/simulate/simulation.h"

namespace kanegen::simulate {
namespace {

nlohmann::ordered_json number(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); }

}  // namespace

std::string summary_json(const SimulationResult& r) {
  nlohmann::ordered_json j;
  j["contact_time_s"] = r.taken_off ? number(r.contact_time_s) : nlohmann::ordered_json();
  j["jump_height_m"] = r.taken_off ? number(r.jump_height_m) : nlohmann::ordered_json();
  for (const SimulationResult::Metric& m : r.metrics) {
    if (m.keys.empty()) {
      j[m.name] = number(m.values[0]);
      continue;
    }
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < m.keys.size(); ++k) o[m.keys[k]] = number(m.values[k]);
    j[m.name] = o;
  }
  j["taken_off"] = r.taken_off;
  j["takeoff_com_height_m"] = r.taken_off ? number(r.takeoff_com_height_m) : nlohmann::ordered_json();
  j["takeoff_com_velocity_m_s"] = r.taken_off && std::isfinite(r.takeoff_com_vx)
                                     ? nlohmann::ordered_json::array({number(r.takeoff_com_vx), number(r.takeoff_com_vy)})
                                     : nlohmann::ordered_json();
  j["standing_com_height_m"] = number(r.standing_com_height_m);
  j["first_touchdown_s"] = number(r.first_touchdown_s);
  j["takeoff_s"] = r.taken_off ? number(r.first_touchdown_s + r.contact_time_s) : nlohmann::ordered_json();
  j["flights_before_min"] = r.flights_before_min;
  j["flight_time_before_min_s"] = number(r.flight_time_before_min_s);
  j["t_final_s"] = number(r.t_final);
  j["rhs_evaluations"] = r.rhs_evaluations;
  j["steps"] = r.steps;
  j["events"] = r.events;
  j["jacobians"] = r.jacobians;
  j["solver_restarts"] = r.solver_restarts;
  j["clamp_events_suspended"] = r.clamp_events_suspended;
  j["wall_time_s"] = number(r.wall_time_s);
  return j.dump(2) + "\n";
}

void write_summary(const SimulationResult& r, const std::string& path) { write_file_atomically(path, summary_json(r)); }

void write_timeseries(const SimulationResult& r, const std::string& path) {
  CsvWriter w(path, r.columns);
  for (const auto& row : r.rows) w.row(row);
  w.close();
}

}  // namespace kanegen::simulate
