// kanegen fit: the objective of a match: a decision vector -> the scenario of each trial with the
// varied numbers set -> its simulation -> the comparison with the trial's recording -> the score
// (score.h). Fitted trials are averaged; held-out trials are scored with the same shared values.
#pragma once

#include <atomic>
#include <map>
#include <set>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kanegen/data/quintic_spline.h"
#include "kanegen/data/recording.h"
#include "kanegen/fit/match_file.h"
#include "kanegen/fit/optimiser.h"
#include "kanegen/fit/score.h"
#include "kanegen/model.h"
#include "kanegen/simulate/simulation.h"

namespace kanegen::fit {

// a trial's recording, ready to compare: splines of its compared channels, its scalars
// a recorded scalar's value for one trial's recording (its events, when the scalar reads them)
double recorded_scalar(const ScalarSpec& s, const data::Recording& recording);

struct TrialData {
  TrialSpec spec;
  data::Recording recording;
  double t0 = 0;     // recording time of the simulation's t = 0 (MatchSpec::time_zero_event)
  double t_end = 0;  // recording time the comparison ends (time_end_event, else the recording's end)
  std::vector<std::shared_ptr<const data::QuinticSpline>> splines;  // (channels), recorded * scale + offset
  std::map<std::string, double> scalars;
};

// one trial simulated and scored
struct TrialEvaluation {
  std::string trial;
  bool fitted = true;
  bool failed = false;  // the simulation threw, or the score is not finite
  std::string error;
  Breakdown score;
  simulate::SimulationResult result;
  Comparison comparison;
};

class Objective {
 public:
  // reads the trials' recordings and the score; model: the scenario's model (outlives this)
  Objective(MatchSpec spec, const Model& model);

  const MatchSpec& spec() const { return spec_; }
  // the search space: the parameters in the match's order, a per-trial one once per fitted trial
  // (in the trials' order); log-scale parameters as log(value)
  std::size_t dimension() const { return lower_.size(); }
  Problem problem() const;
  // the varied numbers' (dotted name, value) of trial k at x (k indexes spec().trials)
  std::vector<std::pair<std::string, double>> values(const std::vector<double>& x, std::size_t trial) const;
  simulate::ScenarioFile scenario(const std::vector<double>& x, std::size_t trial) const;
  // simulate and score trial k; never throws (a failure is recorded in the result)
  TrialEvaluation evaluate(const std::vector<double>& x, std::size_t trial) const;
  // the mean score of the fitted trials; a failed simulation scores kFailedScore + 100 (1 - t/t_end)
  // when CVODE stopped at t, kFailedScore + 100 when it could not start; failures() counts them
  double fitness(const std::vector<double>& x) const;
  // fitness(x), with `blocks` set to the fitted trials' least-squares residuals (score.h), each
  // trial's divided by sqrt(fitted trials): their squares sum to the mean of the match scores'
  // squares. Empty when a simulation failed.
  double least_squares(const std::vector<double>& x, std::vector<std::vector<double>>& blocks) const;
  long failures() const { return failures_->load(); }

  static constexpr double kFailedScore = 1000.0;  // a failed simulation scores at least this (in %)

 private:
  Comparison compare(const simulate::SimulationResult& r, const TrialData& d) const;
  // the mean score of the fitted trials; with blocks, their least-squares residuals too
  double fitted_mean(const std::vector<double>& x, std::vector<std::vector<double>>* blocks) const;
  MatchSpec spec_;
  const Model& model_;
  simulate::ScenarioFile base_;  // the scenario with the match's sets
  ScoreDefinition score_;
  std::set<std::string> penalty_columns_;  // simulated channels the score reads beyond the compared ones
  std::vector<TrialData> trials_;
  std::vector<double> lower_, upper_, start_;
  double t_end_ = 1.0;     // the scenario's events.t_end_s, for grading failures
  std::vector<int> slot_;  // per parameter: its first index in x (per-trial ones: + fitted trial index)
  std::shared_ptr<std::atomic<long>> failures_ = std::make_shared<std::atomic<long>>(0);
};

}  // namespace kanegen::fit
