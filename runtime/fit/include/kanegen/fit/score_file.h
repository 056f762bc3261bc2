// kanegen fit: a score definition read from a table of the project's TOML tree (the `score` table
// of a match file, docs/score.md), and the presets written in the same form.
//
//   [score]
//   preset = "mcerlain_naylor2017"        # or "mcerlain_naylor2017_com"; nothing else with it
//
//   [score]                              # or a definition of one's own
//   total = "score"                      # the root component
//   [[score.component]]                  # name, kind and the kind's keys
//   [[score.penalty]]                    # name, kind and the kind's keys
//
// Every error is a simulate::ScenarioError "file:line:col: what"; unknown keys are errors, and so
// are duplicate names, components no one uses, components used twice and cycles.
#pragma once

#include <string>
#include <vector>

#include "kanegen/fit/score.h"
#include "kanegen/simulate/scenario_file.h"

namespace kanegen::fit {

// the definition in `score` (a table of the tree)
ScoreDefinition read_score(const simulate::Value& score);

// the presets' names, and each one's text: a match file (format kanegen.match/1) holding only its
// `score` table, what read_score expands `preset = name` to. Throws std::invalid_argument on an
// unknown name.
std::vector<std::string> preset_names();
const std::string& preset_text(const std::string& name);

// the preset `name` read (its errors name the file "preset <name>")
ScoreDefinition preset(const std::string& name);

}  // namespace kanegen::fit
