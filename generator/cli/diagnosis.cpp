// kanegen diagnose: the forward selection (diagnosis.h). Every step is a match file written into
// the output folder and run as `kanegen match` runs it (diagnosis_steps.h), so each can be read and
// rerun by hand.
#include "diagnosis.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "diagnosis_steps.h"
#include "kanegen/fit/match_file.h"
#include "kanegen/fit/objective.h"
#include "kanegen/atomic_file.h"
#include "match_runner.h"

namespace kanegen::cli {
namespace {

namespace fs = std::filesystem;
using namespace diagnosis;

// one diagnosis run: the base, then rounds of candidates, into diagnosis.json
class Diagnosis {
 public:
  Diagnosis(const DiagnosisSpec& d, fit::IslandRunner& runner, const std::string& outdir, bool quiet)
      : d_(d), runner_(runner), out_(fs::absolute(outdir).lexically_normal().string()), quiet_(quiet), library_(load_mechanisms(d)) {
    fs::create_directories(out_);
    j_["diagnosis"] = fs::absolute(d.file).string();
    j_["rule"] = {{"fit", "control fit - candidate fit > spread + per_parameter x new numbers"},
                  {"held_out", "mean held-out (control) - mean held-out (candidate) > held_out_spread"},
                  {"control", "the round's base refitted as its candidates are (from its own fit, the same budget), "
                              "without a mechanism"},
                  {"spread", "max(min_spread, the range over the seeds of the base fit, of the round's control fit "
                             "and of the candidate's fit)"},
                  {"held_out_spread", "max(spread, the range over the held-out seeds of the control's and of the "
                                      "candidate's mean held-out score)"},
                  {"per_parameter", d.rule.per_parameter}, {"min_spread", d.rule.min_spread},
                  {"seeds", d.seeds}, {"candidate_seeds", d.candidate_seeds}, {"held_out_seeds", d.held_out_seeds},
                  {"fit_budget", d.fit_budget}, {"held_out_budget", d.held_out_budget}};
    if (d.screening_budget > 0)
      j_["screening"] = {{"what", "each candidate fitted with only its new numbers varied, from the base's fit; "
                                  "the leaders by that fit assessed in full"},
                         {"budget", d.screening_budget}, {"leaders", d.screening_leaders}};
  }

  void run() {
    base();
    j_["rounds"] = Json::array();
    j_["accepted"] = Json::array();
    for (unsigned r = 1; r <= d_.max_rounds; ++r) {
      if (round(r)) continue;
      // nothing passed: the control is the final model refitted, kept when it fits better
      if (r > 1 && control_.fitted.score < state_.assessed.fitted.score) state_.assessed = control_;
      break;
    }
    j_["after"] = {{"fit", state_.assessed.fitted.score}, {"held_out_mean", state_.assessed.held_out_mean()},
                   {"held_out", held_out_json(state_.assessed)}, {"fit_files", state_.assessed.fitted.out}};
    j_["simulations"] = simulations_;
    j_["summary"] = summary_text(j_);
    write_file_atomically(out_ + "/diagnosis.json", j_.dump(2) + "\n");
    write_file_atomically(out_ + "/summary.txt", j_["summary"].get<std::string>());
    fmt::print("{}", j_["summary"].get<std::string>());
  }

 private:
  void say(const std::string& s) const {
    if (!quiet_) fmt::print("{}\n", s);
    std::fflush(stdout);
  }

  // one fit per seed (their spread), the best one's held-out refits, the where-analysis
  void base() {
    std::vector<Fit> seeds;
    for (unsigned s : d_.seeds) {
      seeds.push_back(fit(runner_, d_.match, fmt::format("{}/base/seed_{}", out_, s), d_.fit_budget, s, quiet_));
      say(fmt::format("base, seed {}: {:.4f} %", s, seeds.back().score));
    }
    const Fit best = *std::min_element(seeds.begin(), seeds.end(), [](const Fit& a, const Fit& b) { return a.score < b.score; });
    double lo = best.score, hi = best.score;
    for (const Fit& f : seeds) hi = std::max(hi, f.score);
    spread_ = std::max(d_.rule.min_spread, hi - lo);
    const fit::MatchSpec m = fit::load_match(d_.match);
    state_.model = fs::absolute(simulate::scenario_model(simulate::ScenarioFile::load(m.scenario)).file).string();
    state_.assessed = assess(runner_, best, d_, out_ + "/base", quiet_);
    for (const Fit& f : seeds) simulations_ += f.simulations;
    simulations_ += state_.assessed.held_out_simulations;  // the best seed's fit is counted above
    say(fmt::format("base: fit {:.4f} %, held out {:.4f} %, seed spread {:.4f}", best.score, state_.assessed.held_out_mean(), spread_));
    j_["base"] = {{"model", state_.model}, {"fit", best.score}, {"seeds", Json::array()}, {"spread", spread_},
                  {"held_out", held_out_json(state_.assessed)}, {"held_out_seeds", state_.assessed.held_out_seed_means},
                  {"held_out_mean", state_.assessed.held_out_mean()}};
    for (const Fit& f : seeds) j_["base"]["seeds"].push_back(f.score);
    LoadedMatch where = load_match_and_model(best.match, {}, {fmt::format("scenario={}/best.toml", best.out)});
    j_["where"] = residuals_json(*where.objective, d_.phases, "2-14,16-26", {}, 10);
    j_["before"] = {{"fit", best.score}, {"held_out_mean", state_.assessed.held_out_mean()}};
  }

  // improvement on the round's control (> 0: better)
  double fit_gain(const Assessed& a) const { return control_.fitted.score - a.fitted.score; }
  double held_gain(const Assessed& a) const { return control_.held_out_mean() - a.held_out_mean(); }

  // a step of a round (a candidate or the control): fitted from the round's base fit with each of
  // the first candidate_seeds seeds (the first seed's in dir/fit, the others' in dir/fit_seed_S),
  // the best fit's held-out trials refitted, its simulations counted
  Assessed refit(const std::string& match, const std::string& dir) {
    const std::string from = state_.assessed.fitted.out + "/best.toml";
    std::vector<Fit> fits;
    for (std::size_t k = 0; k < d_.candidate_seeds; ++k) {
      fits.push_back(fit(runner_, match, seed_fit_dir(dir, d_, k), d_.fit_budget, d_.seeds[k], quiet_, from));
    }
    const auto best = std::min_element(fits.begin(), fits.end(), [](const Fit& a, const Fit& b) { return a.score < b.score; });
    Assessed a = assess(runner_, *best, d_, dir, quiet_);
    for (const Fit& f : fits) {
      a.seed_scores.push_back(f.score);
      if (&f != &*best) a.seed_simulations += f.simulations;
    }
    simulations_ += a.simulations();
    return a;
  }

  // the spread a candidate's gains must beat: the base's, the control's and its own seed range
  double spread_for(const Assessed& a) const { return std::max({spread_, control_.seed_range(), a.seed_range()}); }
  // the spread a candidate's held-out gain must beat: that, and the held-out refits' own seed ranges
  double held_out_spread_for(const Assessed& a) const {
    return std::max({spread_for(a), control_.held_out_seed_range(), a.held_out_seed_range()});
  }

  // one candidate: its files, fit, held-out refits and the rule's verdict; its record in `r`
  bool candidate(const Mechanism& mech, unsigned round, const std::string& base_name, Json& r, Assessed& a) {
    const std::string dir = fmt::format("{}/round_{}/{}", out_, round, mech.name);
    const std::string match = write_candidate(state_, base_name, mech, dir);
    a = refit(match, dir);
    const int n = new_numbers(match, state_.assessed.fitted.match);
    const double spread = spread_for(a);
    const double need_fit = spread + d_.rule.per_parameter * n, need_held = held_out_spread_for(a);
    const bool ok = fit_gain(a) > need_fit && (a.held_out.empty() || held_gain(a) > need_held);
    say(fmt::format("round {}, {}: fit {:.4f} % ({:+.4f}, needs {:.4f}; seed range {:.4f}), held out {:.4f} % ({:+.4f}, needs {:.4f}): {}",
                    round, mech.name, a.fitted.score, -fit_gain(a), need_fit, a.seed_range(), a.held_out_mean(), -held_gain(a), need_held,
                    ok ? "passes" : "fails"));
    r["candidates"].push_back({{"mechanism", mech.name}, {"description", mech.description}, {"signature", mech.signature},
                               {"new_numbers", n}, {"fit", a.fitted.score}, {"seeds", a.seed_scores}, {"spread", spread},
                               {"held_out", held_out_json(a)}, {"held_out_seeds", a.held_out_seed_means},
                               {"held_out_mean", a.held_out_mean()}, {"fit_improvement", fit_gain(a)}, {"fit_needed", need_fit},
                               {"held_out_improvement", held_gain(a)}, {"held_out_needed", need_held}, {"passed", ok},
                               {"files", dir}});
    if (screening_.count(mech.name)) r["candidates"].back()["screening"] = screening_[mech.name];
    return ok;
  }

  // the mechanisms not accepted and not in the base (those recorded as skipped in `r`)
  std::vector<const Mechanism*> eligible(const ModelFacts& base_model, Json& r) const {
    std::vector<const Mechanism*> out;
    for (const Mechanism& mech : library_) {
      if (std::count(state_.accepted.begin(), state_.accepted.end(), mech.name)) continue;
      if (base_has(mech, base_model, state_.assessed.fitted.match))
        r["skipped"].push_back({{"mechanism", mech.name}, {"reason", "the base has it"}});
      else
        out.push_back(&mech);
    }
    return out;
  }

  // with screening, each mechanism fitted with only its new numbers varied, from the base's fit;
  // the leaders by that fit returned (best first), the others recorded in `r` as screened out
  std::vector<const Mechanism*> screened(std::vector<const Mechanism*> mechs, unsigned round, const std::string& base_name,
                                         Json& r) {
    if (d_.screening_budget <= 0) return mechs;
    std::map<const Mechanism*, double> gain;
    for (const Mechanism* mech : mechs) {
      const std::string dir = fmt::format("{}/round_{}/{}", out_, round, mech->name);
      const std::string match = write_screening(write_candidate(state_, base_name, *mech, dir), state_.assessed.fitted.match,
                                                mech->couples, dir + "/screening");
      const Fit f = fit(runner_, match, dir + "/screening/fit", d_.screening_budget, d_.seeds.front(), quiet_,
                        state_.assessed.fitted.out + "/best.toml");
      simulations_ += f.simulations;
      gain[mech] = state_.assessed.fitted.score - f.score;
      screening_[mech->name] = {{"fit", f.score}, {"improvement", gain[mech]}, {"files", dir + "/screening"}};
      say(fmt::format("round {}, {} screened: fit {:.4f} % ({:+.4f} on the base's fit)", round, mech->name, f.score, -gain[mech]));
    }
    std::stable_sort(mechs.begin(), mechs.end(), [&](const Mechanism* a, const Mechanism* b) { return gain[a] > gain[b]; });
    r["screened_out"] = Json::array();
    for (std::size_t k = d_.screening_leaders; k < mechs.size(); ++k) {
      Json out = {{"mechanism", mechs[k]->name}};
      out.update(screening_[mechs[k]->name]);
      r["screened_out"].push_back(out);
    }
    if (mechs.size() > d_.screening_leaders) mechs.resize(d_.screening_leaders);
    return mechs;
  }

  // a round over the mechanisms not yet in the base; false when none passes
  bool round(unsigned round) {
    const ModelFacts base_model = model_of(state_.assessed.fitted.match);
    screening_.clear();
    const std::string cdir = fmt::format("{}/round_{}/control", out_, round);
    control_ = refit(write_control(state_, cdir), cdir);
    say(fmt::format("round {}, control: fit {:.4f} % (seed range {:.4f}), held out {:.4f} %", round, control_.fitted.score,
                    control_.seed_range(), control_.held_out_mean()));
    Json r = {{"round", round}, {"candidates", Json::array()}, {"skipped", Json::array()},
              {"control", {{"fit", control_.fitted.score}, {"seeds", control_.seed_scores}, {"spread", control_.seed_range()},
                           {"held_out", held_out_json(control_)}, {"held_out_seeds", control_.held_out_seed_means},
                           {"held_out_mean", control_.held_out_mean()}, {"files", cdir}}}};
    std::vector<std::pair<Assessed, const Mechanism*>> passed;
    for (const Mechanism* mech : screened(eligible(base_model, r), round, base_model.name, r)) {
      Assessed a;
      if (candidate(*mech, round, base_model.name, r, a)) passed.emplace_back(a, mech);
    }
    if (passed.empty()) {
      r["accepted"] = nullptr;
      j_["rounds"].push_back(r);
      return false;
    }
    const auto win = std::max_element(passed.begin(), passed.end(),
                                      [&](const auto& a, const auto& b) { return held_gain(a.first) < held_gain(b.first); });
    const Mechanism& m = *win->second;
    r["accepted"] = m.name;
    // look-alikes: the other passing candidates within the spread (the larger of the two) of the
    // winner's held-out gain
    r["look_alikes"] = Json::array();
    for (const auto& [a, mech] : passed)
      if (mech != &m && held_gain(win->first) - held_gain(a) <= std::max(held_out_spread_for(win->first), held_out_spread_for(a)))
        r["look_alikes"].push_back({{"mechanism", mech->name}, {"held_out_improvement", held_gain(a)}});
    j_["rounds"].push_back(r);
    j_["accepted"].push_back({{"mechanism", m.name}, {"round", round}, {"files", fmt::format("{}/round_{}/{}", out_, round, m.name)},
                              {"fit", win->first.fitted.score}, {"held_out_mean", win->first.held_out_mean()}});
    state_.model = fmt::format("{}/round_{}/{}/model.toml", out_, round, m.name);
    state_.assessed = win->first;
    state_.accepted.push_back(m.name);
    say(fmt::format("round {}: accepted {}", round, m.name));
    return true;
  }

  const DiagnosisSpec& d_;
  fit::IslandRunner& runner_;
  const std::string out_;
  const bool quiet_;
  const std::vector<Mechanism> library_;
  double spread_ = 0;
  State state_;
  Assessed control_;  // the round's control
  std::map<std::string, Json> screening_;  // the round's screening fits, by mechanism
  long simulations_ = 0;  // of every fit and refit, read back ones included
  Json j_;
};

}  // namespace

void run_diagnosis(const DiagnosisSpec& d, const std::string& outdir, bool quiet, fit::IslandRunner& runner) {
  Diagnosis(d, runner, outdir, quiet).run();
}

}  // namespace kanegen::cli
