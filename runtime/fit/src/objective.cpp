// kanegen fit: the objective of a match (objective.h)
#include "kanegen/fit/objective.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "kanegen/data/jump_height.h"
#include "kanegen/data/recording_io.h"
#include "kanegen/fit/score_file.h"

namespace kanegen::fit {
double recorded_scalar(const ScalarSpec& s, const data::Recording& recording) {
  if (!s.from_events) return s.value;
  const double between = recording.event(s.event_to) - recording.event(s.event_from);
  return s.flight_height ? data::jump_height_from_flight_time(between) : between;
}

namespace {

// value of a parameter from its search coordinate, and back
double value_of(const ParameterSpec& p, double x) { return p.log ? std::exp(x) : x; }
double coordinate_of(const ParameterSpec& p, double v) { return p.log ? std::log(v) : v; }

TrialData load_recorded(const TrialSpec& t, const MatchSpec& m) {
  TrialData d;
  d.spec = t;
  d.recording = data::read_recording(t.recording);
  d.t0 = d.recording.event(m.time_zero_event);
  d.t_end = HUGE_VAL;
  for (const ChannelSpec& c : m.channels) {
    // the sum of the recorded channels (on the first one's samples: they must share them)
    const data::RecordingChannel& first = d.recording.channel(c.recorded[0]);
    std::vector<double> sum = first.v;
    for (std::size_t j = 1; j < c.recorded.size(); ++j) {
      const data::RecordingChannel& rc = d.recording.channel(c.recorded[j]);
      if (rc.t != first.t)
        throw std::runtime_error("channel '" + c.name + "': '" + c.recorded[j] + "' and '" + c.recorded[0] +
                                 "' have different samples");
      for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += rc.v[k];
    }
    std::vector<double> tt, vv;
    for (std::size_t k = 0; k < first.t.size(); ++k)
      if (std::isfinite(sum[k])) {
        tt.push_back(first.t[k]);
        vv.push_back(sum[k] * c.scale + c.offset);
      }
    d.splines.push_back(std::make_shared<data::QuinticSpline>(tt, vv));
    d.t_end = std::min(d.t_end, d.splines.back()->t_last());
  }
  if (!m.time_end_event.empty()) d.t_end = std::min(d.t_end, d.recording.event(m.time_end_event));
  for (const ScalarSpec& s : m.scalars) d.scalars[s.name] = recorded_scalar(s, d.recording);
  return d;
}

// the recording of a trial; its errors name the trial's table
TrialData load_trial(const TrialSpec& t, const MatchSpec& m) {
  try {
    return load_recorded(t, m);
  } catch (const simulate::ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    throw simulate::ScenarioError(fmt::format("{}: trial '{}': {}", t.at.str(), t.name, e.what()));
  }
}

// the names the score reads that the match file must provide: compared channels, recorded scalars
void check_needs(const ScoreDefinition& score, const MatchSpec& m) {
  const Needs n = needs(score);
  for (const std::string& c : n.channels)
    if (std::none_of(m.channels.begin(), m.channels.end(), [&](const ChannelSpec& s) { return s.name == c; }))
      throw simulate::ScenarioError(
          fmt::format("{}: the score compares channel '{}': no [[channel]] of that name", m.score.at.str(), c));
  for (const std::string& c : n.scalars)
    if (std::none_of(m.scalars.begin(), m.scalars.end(), [&](const ScalarSpec& s) { return s.name == c; }))
      throw simulate::ScenarioError(
          fmt::format("{}: the score compares scalar '{}': it is not in [scalars]", m.score.at.str(), c));
}

// the simulation's scalars a score may read: contact time, jump height, flights, and every metric
// (a keyed one as name.key)
std::map<std::string, double> simulated_scalars(const simulate::SimulationResult& r) {
  std::map<std::string, double> s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s["contact_time_s"] = r.taken_off ? r.contact_time_s : r.t_final - (std::isfinite(r.first_touchdown_s) ? r.first_touchdown_s : 0);
  s["jump_height_m"] = std::isfinite(r.jump_height_m) ? r.jump_height_m : nan;
  s["flight_time_before_min_s"] = r.flight_time_before_min_s;
  s["flights_before_min"] = r.flights_before_min;
  s["takeoff_com_height_m"] = r.takeoff_com_height_m;
  for (const auto& m : r.metrics) {
    if (m.keys.empty()) s[m.name] = m.values[0];
    for (std::size_t k = 0; k < m.keys.size(); ++k) s[m.name + "." + m.keys[k]] = m.values[k];
  }
  return s;
}

}  // namespace

Objective::Objective(MatchSpec spec, const Model& model) : spec_(std::move(spec)), model_(model) {
  base_ = simulate::ScenarioFile::load(spec_.scenario);
  for (const std::string& a : spec_.sets) base_.set(a);
  if (const simulate::Value* t = base_.find("events.t_end_s"); t && t->is_number()) t_end_ = t->number;
  score_ = read_score(spec_.score);
  check_needs(score_, spec_);
  penalty_columns_ = needs(score_).simulated_channels;
  for (const TrialSpec& t : spec_.trials) trials_.push_back(load_trial(t, spec_));
  const long fitted = std::count_if(spec_.trials.begin(), spec_.trials.end(), [](const TrialSpec& t) { return t.fitted; });
  for (const ParameterSpec& p : spec_.parameters) {
    slot_.push_back(static_cast<int>(lower_.size()));
    for (long k = 0; k < (p.per_trial ? fitted : 1); ++k) {
      lower_.push_back(coordinate_of(p, p.lower));
      upper_.push_back(coordinate_of(p, p.upper));
      start_.push_back(coordinate_of(p, std::clamp(p.start, p.lower, p.upper)));
    }
  }
}

std::vector<std::pair<std::string, double>> Objective::values(const std::vector<double>& x, std::size_t trial) const {
  // the trial's place among the fitted ones picks its per-trial values; a held-out trial keeps the
  // scenario's own per-trial values
  long fitted_index = -1;
  for (std::size_t k = 0; k <= trial; ++k)
    if (spec_.trials[k].fitted) ++fitted_index;
  const bool fitted = spec_.trials[trial].fitted;
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t i = 0; i < spec_.parameters.size(); ++i) {
    const ParameterSpec& p = spec_.parameters[i];
    if (p.per_trial && !fitted) continue;
    const std::size_t at = slot_[i] + (p.per_trial ? fitted_index : 0);
    out.emplace_back(p.name, value_of(p, x.at(at)));
  }
  return out;
}

simulate::ScenarioFile Objective::scenario(const std::vector<double>& x, std::size_t trial) const {
  simulate::ScenarioFile f = base_;
  for (const std::string& a : spec_.trials[trial].sets) f.set(a);
  for (const auto& [name, v] : values(x, trial)) f.set_number(name, v);
  return f;
}

Comparison Objective::compare(const simulate::SimulationResult& r, const TrialData& d) const {
  Comparison c;
  const std::size_t it = 0;  // time_s is the first column
  for (std::size_t k = 0; k < spec_.channels.size(); ++k) {
    const ChannelSpec& ch = spec_.channels[k];
    const auto col = std::find(r.columns.begin(), r.columns.end(), ch.simulated);
    if (col == r.columns.end()) throw std::runtime_error(fmt::format("channel '{}': the simulation has no column '{}'", ch.name, ch.simulated));
    const std::size_t ic = static_cast<std::size_t>(col - r.columns.begin());
    Series sim, rec;
    const data::QuinticSpline& sp = *d.splines[k];
    for (const auto& row : r.rows) {
      const double tr = row[it] + d.t0;
      if (tr < sp.t_first() || tr > d.t_end) continue;
      sim.t.push_back(row[it]);
      sim.v.push_back(row[ic]);
      rec.t.push_back(row[it]);
      rec.v.push_back(sp(tr));
    }
    c.channels[ch.name] = {std::move(sim), std::move(rec)};
  }
  c.simulated_scalars = simulated_scalars(r);
  c.recorded_scalars = d.scalars;
  // the columns penalties read, not every column
  for (std::size_t ic = 1; ic < r.columns.size(); ++ic) {
    if (!penalty_columns_.count(r.columns[ic])) continue;
    Series s;
    for (const auto& row : r.rows) {
      s.t.push_back(row[it]);
      s.v.push_back(row[ic]);
    }
    c.simulated_only[r.columns[ic]] = std::move(s);
  }
  return c;
}

TrialEvaluation Objective::evaluate(const std::vector<double>& x, std::size_t trial) const {
  TrialEvaluation e;
  e.trial = spec_.trials[trial].name;
  e.fitted = spec_.trials[trial].fitted;
  try {
    const simulate::ScenarioFile f = scenario(x, trial);
    const simulate::Simulation sim = simulate::resolve_simulation(f, model_);
    e.result = simulate::simulate(sim, simulate::initial_state(sim));
    e.comparison = compare(e.result, trials_[trial]);
    e.score = fit::evaluate(score_, e.comparison);
    if (!std::isfinite(e.score.total)) {
      e.failed = true;
      e.error = "the score is not finite";
    }
  } catch (const simulate::SimulationFailure& ex) {
    // graded by how far the simulation got: later failures score less
    e.failed = true;
    e.error = ex.what();
    e.score.total = kFailedScore + 100.0 * std::max(0.0, 1.0 - ex.t() / std::max(1e-9, t_end_));
    return e;
  } catch (const std::exception& ex) {
    e.failed = true;
    e.error = ex.what();
  }
  if (e.failed) e.score.total = kFailedScore + 100.0;
  return e;
}

double Objective::fitted_mean(const std::vector<double>& x, std::vector<std::vector<double>>* blocks) const {
  if (blocks) blocks->clear();
  double sum = 0;
  int n = 0;
  bool failed = false;
  for (std::size_t k = 0; k < spec_.trials.size(); ++k)
    if (spec_.trials[k].fitted) {
      const TrialEvaluation e = evaluate(x, k);
      if (e.failed) ++*failures_;
      failed = failed || e.failed;
      sum += e.score.total;
      ++n;
      if (blocks && !failed)
        for (auto& b : least_squares_residuals(score_, e.comparison)) blocks->push_back(std::move(b));
    }
  if (blocks && failed) blocks->clear();
  if (blocks && n > 1)
    for (auto& b : *blocks)
      for (double& r : b) r /= std::sqrt(static_cast<double>(n));
  return sum / n;
}

double Objective::fitness(const std::vector<double>& x) const { return fitted_mean(x, nullptr); }

double Objective::least_squares(const std::vector<double>& x, std::vector<std::vector<double>>& blocks) const {
  return fitted_mean(x, &blocks);
}

Problem Objective::problem() const {
  Problem p;
  p.lower = lower_;
  p.upper = upper_;
  p.start = start_;
  p.name = "kanegen match " + std::filesystem::weakly_canonical(spec_.file).string();
  p.fitness = [this](const std::vector<double>& x) { return fitness(x); };
  p.least_squares = [this](const std::vector<double>& x, std::vector<std::vector<double>>& blocks) {
    return least_squares(x, blocks);
  };
  return p;
}

}  // namespace kanegen::fit
