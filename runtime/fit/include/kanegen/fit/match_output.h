// kanegen fit: what a match leaves in its output folder (docs/match-format.md):
//   score.json          the best point's score per trial (total, components, penalties) and the
//                       mean over the fitted trials
//   best.toml           the fitted values as an overlay of the scenario (the first fitted trial's)
//   convergence.csv     round, simulations, best score, wall time
//   <trial>/            per trial: best.toml, summary.json, timeseries.csv, score.json and
//                       comparison.csv (each compared channel, simulated and recorded, on the
//                       simulation's time base)
// Every file is written atomically.
#pragma once

#include <string>

#include "kanegen/fit/objective.h"

namespace kanegen::fit {

void write_match_outputs(const Objective& objective, const OptimiserResult& result, const std::string& outdir);

// one trial's comparison channels as CSV text: time_s, then <channel>_simulated, <channel>_recorded
std::string comparison_csv(const Comparison& c);

}  // namespace kanegen::fit
