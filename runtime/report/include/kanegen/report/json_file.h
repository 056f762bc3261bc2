// kanegen report: the JSON files of an output folder (summary.json, score.json, diagnosis.json).
#pragma once

#include <string>

#include "kanegen/report/document.h"

namespace kanegen::report {

// std::runtime_error "path: cannot read", or "path:line:col: what" where the text is not JSON
Json read_json_file(const std::string& path);

// j[key] when j is an object holding a number there, else NaN
double number_at(const Json& j, const char* key);

}  // namespace kanegen::report
