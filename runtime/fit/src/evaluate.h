// kanegen fit: evaluation of one component (with its children) and of one penalty.
#pragma once

#include "kanegen/fit/score.h"

namespace kanegen::fit::detail {

ComponentValue evaluate_component(const Component& k, const Comparison& c);
PenaltyValue evaluate_penalty(const Penalty& p, const Comparison& c);

}  // namespace kanegen::fit::detail
