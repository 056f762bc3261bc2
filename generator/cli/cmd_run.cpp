// kanegen run SCENARIO -o OUTDIR [--set name=value ...] [--list-parameters] [--opensim]
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "jit.h"
#include "kanegen/data/storage.h"
#include "kanegen/fit/synthetic.h"
#include "kanegen/simulate/simulation.h"

namespace kanegen::cli {
namespace {

// name, value, unit and origin of every number of the scenario, then the model's parameters it
// leaves at their defaults
void list_parameters(const simulate::ScenarioFile& f, const Model& m, const std::string& model_file) {
  std::vector<std::string> set;
  for (const simulate::Parameter& p : f.parameters()) {
    std::string unit = p.unit;
    if (p.name.rfind("model.", 0) == 0) {
      set.push_back(p.name.substr(6));
      const int i = m.parameter_index(p.name.substr(6));
      if (i >= 0) unit = m.abi().parameter_units[i];
    }
    fmt::print("{}\t{}\t{}\t{}\n", p.name, p.value, unit, p.at.str());
  }
  const std::vector<double> d = m.default_parameters();
  for (int i = 0; i < m.np(); ++i) {
    const std::string& n = m.parameter_names()[i];
    if (std::find(set.begin(), set.end(), n) != set.end()) continue;
    fmt::print("model.{}\t{}\t{}\t{} (model default)\n", n, d[i], m.abi().parameter_units[i], model_file);
  }
}

// the time series' angles (*_rad), forces (*_N) and torques (*_Nm) as OpenSim motion files in
// dir: one at the output rate, resampled as a noise-free synthetic recording
std::vector<std::string> write_opensim(const simulate::SimulationResult& r, double dt, const std::string& dir) {
  fit::SynthesisSpec spec;
  const auto ends = [](const std::string& s, const std::string& e) {
    return s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
  };
  for (const std::string& c : r.columns) {
    const char* unit = ends(c, "_rad") ? "rad" : ends(c, "_Nm") ? "N m" : ends(c, "_N") ? "N" : nullptr;
    if (unit) spec.channels.push_back({c, c, unit, 1 / dt, 0, 0});
  }
  if (spec.channels.empty()) throw std::runtime_error("run --opensim: the scenario has no *_rad, *_N or *_Nm columns");
  return data::write_opensim_motions(fit::synthesize_recording(r, spec, "simulation"), dir);
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct Opts {
    std::string scenario, out;
    std::vector<std::string> sets;
    bool list = false, opensim = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("run", "simulate a scenario file (docs/scenario-format.md): summary.json, timeseries.csv");
  cmd->add_option("SCENARIO", o->scenario, "scenario file (.toml)")->required();
  cmd->add_option("-o,--out", o->out, "output folder: summary.json and timeseries.csv");
  cmd->add_option("--set", o->sets, "name=value: any number (or switch, text) of the scenario by its dotted name")
      ->take_all();
  cmd->add_flag("--opensim", o->opensim,
                "also write OUTDIR/opensim/: the angles (degrees), forces and torques as OpenSim motion files (.mot)");
  cmd->add_flag("--list-parameters", o->list, "print name, value, unit and origin of every number, and exit");
  cmd->callback([o]() {
    if (o->out.empty() && !o->list) throw std::runtime_error("run: give the output folder (-o OUTDIR)");
    simulate::ScenarioFile file = simulate::ScenarioFile::load(o->scenario);
    for (const std::string& a : o->sets) file.set(a);
    const simulate::ScenarioModel sm = simulate::scenario_model(file);
    RunnableModel rm = load_runnable_model(sm.file);
    const Model& m = *rm.model;
    if (o->list) {
      list_parameters(file, m, sm.file);
      return;
    }
    const simulate::Simulation sim = simulate::resolve_simulation(file, m);
    simulate::SimulationResult r;
    try {
      r = simulate::simulate(sim, simulate::initial_state(sim));
    } catch (const simulate::SimulationFailure& e) {
      // what was computed is kept, under a name that says it is incomplete
      if (e.rows().empty()) throw;
      std::filesystem::create_directories(o->out);
      simulate::SimulationResult partial;
      partial.columns = e.columns();
      partial.rows = e.rows();
      simulate::write_timeseries(partial, o->out + "/timeseries.incomplete.csv");
      throw std::runtime_error(fmt::format("{}; kept {} row{} (up to t = {}) in {}/timeseries.incomplete.csv", e.what(),
                                           e.rows().size(), e.rows().size() == 1 ? "" : "s", e.rows().back().front(), o->out));
    }
    std::filesystem::create_directories(o->out);
    simulate::write_timeseries(r, o->out + "/timeseries.csv");
    simulate::write_summary(r, o->out + "/summary.json");
    const std::vector<std::string> motions =
        o->opensim ? write_opensim(r, sim.dt_out, o->out + "/opensim") : std::vector<std::string>{};
    const std::string outcome =
        r.taken_off ? fmt::format("take-off at {:.4f} s after {:.4f} s of contact", r.first_touchdown_s + r.contact_time_s,
                                  r.contact_time_s)
                    : fmt::format("no take-off, stopped at {:.4f} s", r.t_final);
    fmt::print("{}: {} ({} DOF): {}, jump height {}, {} RHS evaluations, {:.3f} s; wrote {}/summary.json, "
               "timeseries.csv\n",
               o->scenario, m.name(), m.nu(), outcome,
               r.taken_off && sim.jump.enabled ? fmt::format("{:.4f} m", r.jump_height_m) : std::string("-"),
               r.rhs_evaluations, r.wall_time_s, o->out);
    for (const std::string& f : motions) fmt::print("wrote {}\n", f);
  });
}

}  // namespace kanegen::cli
