// kanegen diagnose: a diagnosis file (docs/diagnosis.md) and the library of mechanisms it draws
// on, and the forward selection that adds them to a base model: fit, refit the held-out trials,
// screen each candidate, accept by a rule fixed in advance, repeat.
#pragma once

#include <string>
#include <vector>

#include "kanegen/fit/optimiser.h"

namespace kanegen::cli {

inline const std::string kDiagnosisFormat = "kanegen.diagnosis/1";
inline const std::string kMechanismFormat = "kanegen.mechanism/1";

// one mechanism of the library: a folder with mechanism.toml (what it is, the signature it
// leaves), model.toml (laid over the base model), scenario.toml (laid over the base scenario: the
// new numbers' start values) and parameters.toml (the new numbers' bounds, as match-file
// [[parameter]] entries)
struct Mechanism {
  std::string name, dir;
  std::string description, signature;
  // skipped when the base model has any of them; none: when the mechanism's scenario overlay
  // changes only numbers of the base's scenario
  std::vector<std::string> adds_coordinates;
  // numbers of the base scenario it varies (a capacity the base holds fixed); it is also skipped
  // only when the base match varies every one of them
  std::vector<std::string> frees;
  // the base's varied numbers its screening fit re-tunes with its new ones (patterns); the others
  // stay at the base's fit
  std::vector<std::string> couples;
};

// the acceptance rule, fixed before anything is fitted: a candidate passes when its fit improves
// on the round's control by more than the seed-to-seed spread (the largest of the base's, the
// control's and its own) plus per_parameter x its new numbers, and its held-out trials
// (trial-specific numbers refitted, physical ones frozen) improve by more than the spread
struct AcceptanceRule {
  double per_parameter = 0.05;  // score (%) each new number must earn
  double min_spread = 0.01;     // the spread used when the seeds agree more closely (score %)
};

struct DiagnosisSpec {
  std::string file;
  std::string match;                        // the base match file
  std::vector<std::string> mechanism_dirs;  // folders of mechanism folders
  std::vector<std::string> trial_specific;  // patterns of the varied numbers refitted on held-out trials
  std::vector<unsigned> seeds{1, 2};        // of the base fit; their spread enters the rule
  std::size_t candidate_seeds = 2;          // the first this many seeds fit each candidate and control (default: all)
  std::size_t held_out_seeds = 1;           // the first this many seeds refit each held-out trial
  long fit_budget = 600, held_out_budget = 300;
  // screening: each candidate first fitted with only its new numbers varied (this many simulations,
  // 0: no screening); the best `screening_leaders` by that fit are assessed in full
  long screening_budget = 0;
  std::size_t screening_leaders = 2;
  unsigned max_rounds = 3;
  std::vector<std::string> phases;          // of the where-analysis (kanegen residuals --phase)
  AcceptanceRule rule;
};

// read a diagnosis file; paths relative to it. Throws simulate::ScenarioError (file:line:col)
DiagnosisSpec load_diagnosis(const std::string& path);

// the mechanisms of the spec's folders, in name order. Throws simulate::ScenarioError
std::vector<Mechanism> load_mechanisms(const DiagnosisSpec& d);

// the whole diagnosis into outdir (diagnosis.json, summary.txt and every step's files), its fits'
// islands evolved by `runner` (threads, or MPI ranks); a step whose outputs exist is read back,
// so a killed run resumes where it stopped
void run_diagnosis(const DiagnosisSpec& d, const std::string& outdir, bool quiet, fit::IslandRunner& runner);

}  // namespace kanegen::cli
