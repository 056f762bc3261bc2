// a match file read, with its scenario's model generated and loaded (loaded_match.h)
#include "loaded_match.h"

namespace kanegen::cli {

LoadedMatch load_match_and_model(const std::string& path, const std::vector<std::string>& sets,
                                 const std::vector<std::string>& match_sets) {
  fit::MatchSpec spec = fit::load_match(path, match_sets, sets);
  LoadedMatch m;
  simulate::ScenarioFile scenario = simulate::ScenarioFile::load(spec.scenario);
  m.model = load_runnable_model(simulate::scenario_model(scenario).file);
  m.objective = std::make_unique<fit::Objective>(std::move(spec), *m.model.model);
  return m;
}

}  // namespace kanegen::cli
