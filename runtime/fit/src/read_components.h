// kanegen fit: the [[score.component]] entries read and assembled into the tree under `total`, and
// the [[score.penalty]] entries. Errors are simulate::ScenarioError "file:line:col: what".
#pragma once

#include <vector>

#include "kanegen/fit/score.h"
#include "kanegen/simulate/table_reader.h"

namespace kanegen::fit::detail {

// `score` holds `total` and `component`
Component read_component_tree(const simulate::detail::Table& score);

// `score.penalty`, or none when absent
std::vector<Penalty> read_penalties(const simulate::detail::Table& score);

}  // namespace kanegen::fit::detail
