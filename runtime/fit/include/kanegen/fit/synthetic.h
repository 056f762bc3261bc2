// kanegen fit: a synthetic recording from a simulation, written as a lab would record it: chosen
// time-series columns resampled to lab rates (linear between the simulation's samples), Gaussian
// noise of a given standard deviation, a 4th-order zero-lag Butterworth low-pass, events at
// touchdown and take-off. Twin experiments fit a scenario to such a recording of its own
// simulation with known parameters. Read from a TOML file (format "kanegen.synthesis/1"):
//   seed = 7                 time_zero_s = 1.0   (recording time of the simulation's t = 0)
//   [[channel]] name, column, unit, rate_hz, noise (sd, channel unit), cutoff_hz (0: no filter)
#pragma once

#include <string>
#include <vector>

#include "kanegen/data/recording.h"
#include "kanegen/simulate/scenario_file.h"
#include "kanegen/simulate/simulation.h"

namespace kanegen::fit {

struct SyntheticChannel {
  std::string name, column, unit;
  double rate_hz = 1000, noise = 0, cutoff_hz = 0;
};

struct SynthesisSpec {
  unsigned seed = 1;
  double time_zero = 0;  // s
  std::vector<SyntheticChannel> channels;
};

SynthesisSpec read_synthesis(const std::string& path);  // throws simulate::ScenarioError

// the recording (events "touchdown" at the first touchdown, "takeoff" at take-off when there is one)
data::Recording synthesize_recording(const simulate::SimulationResult& r, const SynthesisSpec& s,
                                     const std::string& name);

}  // namespace kanegen::fit
