// kanegen fit: a score breakdown as JSON (nlohmann::ordered_json keeps the definition's order):
//   {"total": t, "match": m, "penalty": p,
//    "components": {"<root>": {"kind": k, "value": v, "of": {"<child>": {...}, ...}}},
//    "penalties": {"<name>": {"kind": k, "measured": x, "value": v, "limit": l}, ...}}
// with "limit" for an over_limit penalty, "range": [lo, hi] for an outside_range one. Non-finite
// numbers are written as null.
#pragma once

#include <nlohmann/json.hpp>

#include "kanegen/fit/score.h"

namespace kanegen::fit {

nlohmann::ordered_json to_json(const Breakdown& b);

}  // namespace kanegen::fit
