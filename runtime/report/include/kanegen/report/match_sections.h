// kanegen report: the sections of a match's output folder (docs/match-format.md, "Output folder"):
// the trials' scores, each trial's breakdown (components, penalties), the convergence curve, the
// fitted values, then each trial's simulation against its recording.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "kanegen/report/document.h"

namespace kanegen::report {

// dir holds score.json and convergence.csv; ids start with id_prefix, titles with title_prefix;
// recordings: trial name ("" the first trial) -> the recording drawn beside its simulation
// (std::runtime_error "--recording NAME: ..." for a name that is not a trial)
std::vector<Json> match_sections(const std::string& dir, const std::string& id_prefix, const std::string& title_prefix,
                                 const std::map<std::string, std::string>& recordings = {});

// one component tree of a breakdown (score.json "components") as table rows: the name indented by
// its depth, kind, value
void add_component_rows(const std::string& name, const Json& component, int depth, Json& rows);

}  // namespace kanegen::report
