// kanegen fit: a match file (docs/match-format.md): which scenario is fitted to which recordings,
// how recording channels map to simulation columns, which of the scenario's numbers are varied
// within which bounds, the score, and the optimiser. TOML, `format = "kanegen.match/1"`, read into
// the scenario tree (includes, overrides and file:line:col errors as scenario files).
#pragma once

#include <string>
#include <vector>

#include "kanegen/simulate/scenario_file.h"

namespace kanegen::fit {

// one recorded trial: a recording directory (kanegen::data recording.toml + CSVs)
struct TrialSpec {
  simulate::Location at;          // its [[trial]] table
  std::string name;
  std::string recording;          // directory (absolute, or relative to the working directory)
  bool fitted = true;             // false: held out (scored with the fitted physical parameters)
  std::vector<std::string> sets;  // scenario --set assignments of this trial (e.g. its touchdown velocities)
};

// recording channels compared with a simulation column: (the sum of the recorded channels) * scale
// + offset is in the column's unit (e.g. two force plates' vertical forces for a model whose foot is
// both feet)
struct ChannelSpec {
  std::string name;                   // the score's name for it
  std::string simulated;              // time-series column
  std::vector<std::string> recorded;  // recording channels, summed (one or more)
  double scale = 1, offset = 0;
};

// a recorded scalar: a number, or from two events of the recording: the time between them, or
// the height of a flight between them (g T^2 / 8)
struct ScalarSpec {
  std::string name;       // the score's name (e.g. contact_time_s)
  bool from_events = false;
  bool flight_height = false;  // g T^2 / 8 of the time T between the events, else T
  double value = 0;
  std::string event_from, event_to;
};

// a varied number of the scenario
struct ParameterSpec {
  std::string name;        // dotted name
  double lower = 0, upper = 0;
  bool log = false;        // searched as log(value)
  bool per_trial = false;  // one value per fitted trial (trial-specific: activations, touchdown velocities)
  double start = 0;        // the scenario's value
};

struct OptimiserSpec {
  std::string algorithm = "cmaes";  // sga, cmaes, sade, de1220, pso_gen, simulated_annealing
  unsigned population = 16;         // per island
  unsigned islands = 2;
  unsigned generations_per_round = 1;
  long budget = 2000;               // simulations
  unsigned seed = 1;
  unsigned restart_after = 0;       // rounds without improvement before an island restarts (0: never)
  std::string polish;               // "" or "compass_search": a local search from the best at the end
  long polish_budget = 200;         // simulations of the polish
  double target = 0;                // stop when the best score reaches it (0: run the budget)
  double sigma0 = 0.3;              // cmaes: the first step, a fraction of each coordinate's range
  // the first populations: "uniform" in the bounds, or "around_start": normal about the start point
  // with start_spread x each coordinate's range as standard deviation, clipped to the bounds
  std::string first_population = "uniform";
  double start_spread = 0.1;
};

struct MatchSpec {
  std::string file;                    // the match file
  std::string scenario;                // scenario file
  std::vector<std::string> sets;       // scenario --set assignments for every trial
  std::string time_zero_event = "touchdown";  // recording time of the simulation's t = 0
  std::string time_end_event;                 // the comparison ends there ("" the recording's end)
  std::vector<TrialSpec> trials;
  std::vector<ChannelSpec> channels;
  std::vector<ScalarSpec> scalars;
  std::vector<ParameterSpec> parameters;  // patterns expanded, in the scenario's order
  simulate::Value score;                  // the [score] table (score.h reads it)
  OptimiserSpec optimiser;
  simulate::ScenarioFile tree;            // the match file's own tree
};

inline const std::string kMatchFormat = "kanegen.match/1";

// read a match file, with match_sets ("name=value" on the match file's values) and scenario_sets
// (added to its `set` list); parameter patterns are expanded against the scenario's numbers with
// those sets applied. Throws simulate::ScenarioError.
MatchSpec load_match(const std::string& path, const std::vector<std::string>& match_sets = {},
                     const std::vector<std::string>& scenario_sets = {});

}  // namespace kanegen::fit
