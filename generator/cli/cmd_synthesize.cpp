// kanegen synthesize SCENARIO SYNTHESIS.toml -o RECORDING_DIR [--opensim] [--set name=value ...]
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.h"
#include "jit.h"
#include "kanegen/data/recording_io.h"
#include "kanegen/data/storage.h"
#include "kanegen/fit/synthetic.h"

namespace kanegen::cli {

void add_synthesize_command(CLI::App& app) {
  struct Opts {
    std::string scenario, synthesis, out, name;
    std::vector<std::string> sets;
    bool opensim = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "synthesize", "simulate a scenario and write it as a lab recording: lab rates, noise, filtering (twin experiments)");
  cmd->add_option("SCENARIO", o->scenario, "scenario file (.toml)")->required();
  cmd->add_option("SYNTHESIS", o->synthesis, "synthesis file: channels, rates, noise, filters (kanegen.synthesis/1)")
      ->required();
  cmd->add_option("-o,--out", o->out, "recording folder (recording.toml and CSVs)")->required();
  cmd->add_flag("--opensim", o->opensim,
                "write the lab's OpenSim motion files (.mot, angles in degrees) into the folder instead of a recording");
  cmd->add_option("--name", o->name, "the recording's trial name (default: the folder's)");
  cmd->add_option("--set", o->sets, "name=value: a number of the scenario")->take_all();
  cmd->callback([o]() {
    simulate::ScenarioFile file = simulate::ScenarioFile::load(o->scenario);
    for (const std::string& a : o->sets) file.set(a);
    const fit::SynthesisSpec spec = fit::read_synthesis(o->synthesis);
    RunnableModel rm = load_runnable_model(simulate::scenario_model(file).file);
    const simulate::Simulation sim = simulate::resolve_simulation(file, *rm.model);
    const simulate::SimulationResult r = simulate::simulate(sim, simulate::initial_state(sim));
    const std::string name = o->name.empty() ? std::filesystem::path(o->out).filename().string() : o->name;
    const data::Recording recording = fit::synthesize_recording(r, spec, name);
    std::string written = o->out;
    if (o->opensim) written = fmt::format("{}", fmt::join(data::write_opensim_motions(recording, o->out), ", "));
    else data::write_recording(recording, o->out);
    fmt::print("{}: {} channels of a simulation ({}), written to {}\n", o->scenario, spec.channels.size(),
               r.taken_off ? fmt::format("take-off after {:.4f} s of contact", r.contact_time_s) : "no take-off", written);
  });
}

}  // namespace kanegen::cli
