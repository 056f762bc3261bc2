// kanegen diagnose: the steps of a diagnosis, each a match file written into the output folder and
// run as `kanegen match` runs it (fit, held-out refits, a candidate's and a control's files), and
// the words of its result. Internal to the diagnosis (diagnosis.cpp, diagnosis_file.cpp).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnosis.h"
#include "kanegen/fit/optimiser.h"
#include "kanegen/simulate/scenario_file.h"

namespace kanegen::cli::diagnosis {

using Json = nlohmann::ordered_json;

// `text` as a path relative to the file that wrote the value, absolute
std::string beside(const simulate::Value& v, const std::string& text);
std::string quoted(const std::string& s);
std::string quoted_list(const std::vector<std::string>& v);
Json read_json(const std::string& path);

// one fitted match
struct Fit {
  std::string match;  // its match file
  std::string out;    // its output folder
  double score = 0;   // mean over its fitted trials
  long simulations = 0;
};

// run `match` into `out` unless its score.json is there and not stale (then read back); a stale
// result is removed with its checkpoint. base_best: the best.toml of the fit this one starts from.
// A match with nothing to vary is scored once at its start (1 simulation, nothing written)
Fit fit(fit::IslandRunner& runner, const std::string& match, const std::string& out, long budget, unsigned seed,
        bool quiet, const std::string& base_best = "");

// a fit (the best of its seeds) and its held-out refits
struct Assessed {
  Fit fitted;
  std::map<std::string, double> held_out;  // trial -> score after its refit
  long held_out_simulations = 0;
  std::vector<double> seed_scores;  // the fit's, one per seed it was fitted with
  long seed_simulations = 0;        // of the other seeds' fits
  std::vector<double> held_out_seed_means;  // the held-out trials' mean score, one per refitting seed
  long simulations() const { return fitted.simulations + held_out_simulations + seed_simulations; }
  double seed_range() const;
  double held_out_mean() const;        // of the trials' best refits
  double held_out_seed_range() const;  // of held_out_seed_means
};

// the folder of a step's fit with the k-th seed: dir/fit for the first, dir/fit_seed_S after
std::string seed_fit_dir(const std::string& dir, const DiagnosisSpec& d, std::size_t k);

// the fit f with each held-out trial of its match refitted with each of the first held_out_seeds
// seeds (dir/held_out_<trial>/fit, fit_seed_S), the best refit the trial's score
Assessed assess(fit::IslandRunner& runner, const Fit& f, const DiagnosisSpec& d, const std::string& dir, bool quiet);

// the base of a round
struct State {
  std::string model;   // model file
  Assessed assessed;   // the current base's best fit
  std::vector<std::string> accepted;
};

// a candidate's files in dir (model, scenario, match: the base with the mechanism laid over it);
// returns its match file
std::string write_candidate(const State& s, const std::string& base_name, const Mechanism& mech, const std::string& dir);

// a candidate's screening match in dir: its match with only the mechanism's new numbers varied
// and those of the base's varied numbers that match `couples` (the other varied numbers removed:
// they stay at the base's fit); returns its match file
std::string write_screening(const std::string& candidate_match, const std::string& base_match,
                            const std::vector<std::string>& couples, const std::string& dir);

// the control of a round: the base refitted as its candidates are (from its own fit, the same
// budget and first population) with no mechanism, so that a candidate's gain is the mechanism's,
// not the extra simulations'; returns its match file
std::string write_control(const State& s, const std::string& dir);

// the model of a match's scenario: its name and coordinates
struct ModelFacts {
  std::string name;
  std::set<std::string> coordinates;
};
ModelFacts model_of(const std::string& match);

// the base has the mechanism: the base model has one of the coordinates it adds, or (adding none)
// its scenario overlay, laid over the base's scenario, changes only numbers (those are the fit's to
// vary); and the base match varies every number it frees
bool base_has(const Mechanism& mech, const ModelFacts& base_model, const std::string& base_match);

// the numbers a candidate's match varies beyond its base's
int new_numbers(const std::string& candidate_match, const std::string& base_match);

Json held_out_json(const Assessed& a);

// the words of a diagnosis.json: where the base's largest residual lies, and the verdict
std::string summary_text(const Json& j);

}  // namespace kanegen::cli::diagnosis
