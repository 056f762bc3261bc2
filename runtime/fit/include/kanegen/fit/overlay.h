// kanegen fit: values of a scenario's numbers written as a scenario overlay: a scenario file that
// includes the base and sets each number where it stands (tables, named entries of arrays, elements
// of plain arrays), so that `kanegen run` of the overlay is the simulation those values give.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "kanegen/simulate/scenario_file.h"

namespace kanegen::fit {

// values: (dotted name, number); assignments: "name=value" as --set takes them (numbers, switches,
// text), applied first. `include` is written as given (a path relative to where the overlay is
// written). Throws simulate::ScenarioError for a name the base does not have.
std::string scenario_overlay(const simulate::ScenarioFile& base, const std::string& include,
                             const std::vector<std::string>& assignments,
                             const std::vector<std::pair<std::string, double>>& values, const std::string& comment);

}  // namespace kanegen::fit
