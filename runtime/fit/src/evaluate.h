// kanegen fit: evaluation of one component (with its children) and of one penalty.
#pragma once

#include "kanegen/fit/score.h"

namespace kanegen::fit::detail {

ComponentValue evaluate_component(const Component& k, const Comparison& c);
PenaltyValue evaluate_penalty(const Penalty& p, const Comparison& c);
// the least-squares blocks of k's leaves (score.h), k's share of the root being `share`
void add_residuals(const Component& k, const Comparison& c, double share, std::vector<std::vector<double>>& out);

}  // namespace kanegen::fit::detail
