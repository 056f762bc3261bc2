// a match file read, with its scenario's model generated and loaded (kanegen match, score, residuals)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "jit.h"
#include "kanegen/fit/objective.h"

namespace kanegen::cli {

struct LoadedMatch {
  RunnableModel model;
  std::unique_ptr<fit::Objective> objective;
};

// sets: scenario "name=value" for every trial; match_sets: values of the match file
LoadedMatch load_match_and_model(const std::string& path, const std::vector<std::string>& sets,
                                 const std::vector<std::string>& match_sets);

}  // namespace kanegen::cli
