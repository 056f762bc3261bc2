// kanegen diagnose: the diagnosis file, the mechanism library and the forward selection
// (diagnosis.h). Every step is a match file written into the output folder and run as
// `kanegen match` runs it, so each can be read and rerun by hand.
#include "diagnosis.h"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "kanegen/atomic_file.h"
#include "kanegen/fit/match_file.h"
#include "kanegen/simulate/table_reader.h"
#include "match_runner.h"

namespace kanegen::cli {
namespace {

namespace fs = std::filesystem;
using simulate::detail::Table;
using Json = nlohmann::ordered_json;

std::string beside(const simulate::Value& v, const std::string& text) {
  return fs::absolute(fs::path(v.at.file).parent_path() / text).lexically_normal().string();
}

std::string quoted(const std::string& s) { return Json(s).dump(); }

std::string quoted_list(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quoted(v[i]);
  return s + "]";
}

bool matches_any(const std::vector<std::string>& patterns, const std::string& name) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return fnmatch(p.c_str(), name.c_str(), 0) == 0; });
}

Json read_json(const std::string& path) {
  std::ifstream f(path);
  return Json::parse(f);
}

// ---- one fitted match ---------------------------------------------------------------------------
struct Fit {
  std::string match;  // its match file
  std::string out;    // its output folder
  double score = 0;   // mean over its fitted trials
  long simulations = 0;
};

// a step's earlier result is stale when its match file or its base's fit is newer than it
bool stale(const std::string& score, const std::string& match, const std::string& base_best) {
  std::error_code ec;
  const auto done = fs::last_write_time(score, ec);
  if (ec) return true;
  for (const std::string& input : {match, base_best})
    if (!input.empty() && fs::exists(input, ec) && fs::last_write_time(input, ec) > done) return true;
  return false;
}

// run `match` into `out` unless its score.json is there and not stale (then read back); a stale
// result is removed with its checkpoint. base_best: the best.toml of the fit this one starts from
Fit fit(fit::IslandRunner& runner, const std::string& match, const std::string& out, long budget, unsigned seed,
        bool quiet, const std::string& base_best = "") {
  std::error_code ec;
  if (fs::exists(out + "/score.json") && stale(out + "/score.json", match, base_best)) fs::remove_all(out, ec);
  if (!fs::exists(out + "/score.json")) {
    MatchOptions o;
    o.match = match;
    o.out = out;
    o.budget = budget;
    o.seed = seed;
    o.resume = true;
    o.quiet = true;
    o.silent = quiet;
    optimise_and_write(o, runner);
  } else if (!quiet) {
    fmt::print("{}: done before, read back\n", out);
  }
  const Json score = read_json(out + "/score.json");
  return {match, out, score["fitted_mean"].get<double>(), score["simulations"].get<long>()};
}

// a step's file, written only when its text changes (its time then says when its inputs did)
void write_step_file(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  std::stringstream old;
  old << in.rdbuf();
  if (!in || old.str() != text) write_file_atomically(path, text);
}

// the names of a match's [[parameter]] entries (patterns as written)
std::vector<std::string> parameter_entries(const fit::MatchSpec& m) {
  std::vector<std::string> out;
  if (const simulate::Value* p = m.tree.root().get("parameter"))
    for (const simulate::Value& e : p->items) out.push_back(e.entry_name());
  return out;
}

// every refit's search: its first population about the fit it starts from
const char* const kSearchAboutTheStart = "[optimiser]\nfirst_population = \"around_start\"\nstart_spread = 0.05\n";

// the held-out refit of trial t: the fit's values as the scenario, the trial's own sets at the
// match level (they set the start and the bounds of the trial-specific numbers), the physical
// numbers removed from the varied ones
std::string write_held_out_match(const Fit& f, const fit::MatchSpec& m, const fit::TrialSpec& t,
                                 const std::vector<std::string>& trial_specific, const std::string& dir) {
  std::vector<std::string> names, physical, sets = m.sets;
  for (const fit::TrialSpec& x : m.trials) names.push_back(x.name);
  for (const std::string& p : parameter_entries(m))
    if (!matches_any(trial_specific, p)) physical.push_back(p);
  sets.insert(sets.end(), t.sets.begin(), t.sets.end());
  std::string s = fmt::format("# kanegen diagnose: trial '{}' held out: {}'s fit with the physical numbers frozen,\n"
                              "# the trial-specific ones refitted from the trial's own state\n"
                              "format = \"kanegen.match/1\"\ninclude = [{}]\nscenario = {}\nset = {}\n\n"
                              "[remove]\ntrial = {}\nparameter = {}\n\n[[trial]]\nname = {}\nrecording = {}\n\n{}",
                              t.name, f.out, quoted(fs::absolute(f.match).string()), quoted(f.out + "/best.toml"),
                              quoted_list(sets), quoted_list(names), quoted_list(physical), quoted(t.name),
                              quoted(fs::absolute(t.recording).string()), kSearchAboutTheStart);
  fs::create_directories(dir);
  write_step_file(dir + "/match.toml", s);
  return dir + "/match.toml";
}

// a fit and its held-out refits
struct Assessed {
  Fit fitted;
  std::map<std::string, double> held_out;  // trial -> score after its refit
  long held_out_simulations = 0;
  long simulations() const { return fitted.simulations + held_out_simulations; }
  double held_out_mean() const {
    double s = 0;
    for (const auto& [k, v] : held_out) s += v;
    return held_out.empty() ? 0.0 : s / held_out.size();
  }
};

Assessed assess(fit::IslandRunner& runner, const Fit& f, const DiagnosisSpec& d, const std::string& dir, bool quiet) {
  Assessed a{f, {}, 0};
  const fit::MatchSpec m = fit::load_match(f.match);
  for (const fit::TrialSpec& t : m.trials) {
    if (t.fitted) continue;
    const std::string hd = dir + "/held_out_" + t.name;
    const std::string file = write_held_out_match(f, m, t, d.trial_specific, hd);
    const Fit h = fit(runner, file, hd + "/fit", d.held_out_budget, d.seeds.front(), quiet, f.out + "/best.toml");
    a.held_out[t.name] = h.score;
    a.held_out_simulations += h.simulations;
  }
  return a;
}

// ---- a candidate: the base with one mechanism laid over it ---------------------------------------
struct State {
  std::string model;   // model file
  Assessed assessed;   // the current base's best fit
  std::vector<std::string> accepted;
};

std::string write_candidate(const State& s, const std::string& base_name, const Mechanism& mech, const std::string& dir) {
  fs::create_directories(dir);
  write_step_file(dir + "/model.toml",
                  fmt::format("# kanegen diagnose: {} with the mechanism '{}' ({})\nname = {}\ninclude = {}\n",
                              s.model, mech.name, mech.dir, quoted(base_name + "_" + mech.name),
                              quoted_list({s.model, mech.dir + "/model.toml"})));
  write_step_file(dir + "/scenario.toml",
                  fmt::format("# kanegen diagnose: the fitted base with the mechanism '{}'\n"
                              "format = \"kanegen.scenario/1\"\ninclude = {}\n\n[model]\nfile = \"model.toml\"\n",
                              mech.name, quoted_list({s.assessed.fitted.out + "/best.toml", mech.dir + "/scenario.toml"})));
  write_step_file(dir + "/match.toml",
                  fmt::format("# kanegen diagnose: the base match with the mechanism '{}' and its numbers,\n"
                              "# from the base's fit\nformat = \"kanegen.match/1\"\ninclude = {}\nscenario = \"scenario.toml\"\n\n{}",
                              mech.name, quoted_list({fs::absolute(s.assessed.fitted.match).string(), mech.dir + "/parameters.toml"}),
                              kSearchAboutTheStart));
  return dir + "/match.toml";
}

// the control of a round: the base refitted as its candidates are (from its own fit, the same
// budget and first population) with no mechanism, so that a candidate's gain is the mechanism's,
// not the extra simulations'
std::string write_control(const State& s, const std::string& dir) {
  fs::create_directories(dir);
  write_step_file(dir + "/match.toml",
                  fmt::format("# kanegen diagnose: the base match refitted from the base's fit, no mechanism\n"
                              "format = \"kanegen.match/1\"\ninclude = {}\nscenario = {}\n\n{}",
                              quoted_list({fs::absolute(s.assessed.fitted.match).string()}),
                              quoted(s.assessed.fitted.out + "/best.toml"), kSearchAboutTheStart));
  return dir + "/match.toml";
}

// the model of a match's scenario: its name and coordinates
struct ModelFacts {
  std::string name;
  std::set<std::string> coordinates;
};
ModelFacts model_of(const std::string& match) {
  LoadedMatch m = load_match_and_model(match, {}, {});
  const auto& q = m.model.model->q_names();
  return {m.model.model->name(), {q.begin(), q.end()}};
}

// a tree of numbers only (tables and arrays of them)
bool only_numbers(const simulate::Value& v) {
  if (v.is_number()) return true;
  if (v.is_table()) return std::all_of(v.fields.begin(), v.fields.end(), [](const auto& f) { return only_numbers(f.second); });
  if (v.is_array()) return std::all_of(v.items.begin(), v.items.end(), only_numbers);
  return false;
}

// `over` is `base` with numbers changed or added only: the same strings, booleans and structure
bool same_but_numbers(const simulate::Value& base, const simulate::Value& over) {
  if (base.kind != over.kind) return false;
  switch (base.kind) {
    case simulate::Value::Kind::number: return true;
    case simulate::Value::Kind::boolean: return base.boolean == over.boolean;
    case simulate::Value::Kind::string: return base.string == over.string;
    case simulate::Value::Kind::array:
      if (base.items.size() != over.items.size()) return false;
      for (std::size_t i = 0; i < base.items.size(); ++i)
        if (!same_but_numbers(base.items[i], over.items[i])) return false;
      return true;
    case simulate::Value::Kind::table:
      for (const auto& [key, v] : over.fields) {
        const simulate::Value* old = base.get(key);
        if (old ? !same_but_numbers(*old, v) : !only_numbers(v)) return false;
      }
      return true;
  }
  return false;
}

// a mechanism that adds no coordinate is in the base when its scenario overlay, laid over the
// base's scenario, changes only numbers (those are the fit's to vary): the base already has what
// it switches on
bool base_has_scenario(const Mechanism& mech, const std::string& base_match) {
  const std::string scenario = fs::absolute(fit::load_match(base_match).scenario).string();
  const simulate::ScenarioFile base = simulate::ScenarioFile::load(scenario);
  const simulate::ScenarioFile over = simulate::ScenarioFile::parse(
      fmt::format("format = \"{}\"\ninclude = {}\n", simulate::kScenarioFormat,
                  quoted_list({scenario, mech.dir + "/scenario.toml"})),
      mech.dir + "/scenario.toml over the base");
  return same_but_numbers(base.root(), over.root());
}

int new_numbers(const std::string& candidate_match, const std::string& base_match) {
  return static_cast<int>(fit::load_match(candidate_match).parameters.size()) -
         static_cast<int>(fit::load_match(base_match).parameters.size());
}

Json held_out_json(const Assessed& a) {
  Json j = Json::object();
  for (const auto& [k, v] : a.held_out) j[k] = v;
  return j;
}

std::string verdict_text(const Json& j) {
  const Json& before = j["before"];
  const Json& after = j["after"];
  std::string s;
  if (j["accepted"].empty()) {
    s = "Nothing is missing: no mechanism of the library passed the rule";
    const Json& r0 = j["rounds"].empty() ? Json() : j["rounds"][0]["candidates"];
    if (!r0.is_null() && !r0.empty()) {
      const Json* best = &r0[0];
      for (const Json& c : r0)
        if (c["fit_improvement"].get<double>() > (*best)["fit_improvement"].get<double>()) best = &c;
      s += fmt::format(" (the best, {}, improved the fit by {:.3f} and the held-out trials by {:.3f}; it needed {:.3f} and {:.3f})",
                       (*best)["mechanism"].get<std::string>(), (*best)["fit_improvement"].get<double>(),
                       (*best)["held_out_improvement"].get<double>(), (*best)["fit_needed"].get<double>(),
                       (*best)["held_out_needed"].get<double>());
    }
    return s + fmt::format(". The base scores {:.3f} % on the fitted trial and {:.3f} % on the held-out trials.\n",
                           before["fit"].get<double>(), before["held_out_mean"].get<double>());
  }
  std::vector<std::string> names;
  for (const Json& a : j["accepted"]) names.push_back(a["mechanism"].get<std::string>());
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) list += (i ? (i + 1 == names.size() ? " and " : ", ") : "") + names[i];
  std::string text = fmt::format("The base model lacks {}. Adding {} lowers the score on the fitted trial from {:.3f} % to {:.3f} % "
                                 "and on the held-out trials from {:.3f} % to {:.3f} %.",
                                 list, names.size() > 1 ? "them" : "it", before["fit"].get<double>(), after["fit"].get<double>(),
                                 before["held_out_mean"].get<double>(), after["held_out_mean"].get<double>());
  for (const Json& r : j["rounds"])
    for (const Json& l : r.value("look_alikes", Json::array()))
      text += fmt::format(" In round {}, {} did as well within the seed spread (held out {:+.3f}): the data do not tell it from {}.",
                          r["round"].get<int>(), l["mechanism"].get<std::string>(), -l["held_out_improvement"].get<double>(),
                          r["accepted"].get<std::string>());
  return text + "\n";
}

// the base's largest score leaf and largest residual cell, in words
std::string where_text(const Json& j) {
  for (const auto& [trial, t] : j["where"]["trials"].items()) {
    if (!t.contains("leaves") || t["leaves"].empty()) continue;
    const Json* leaf = &t["leaves"][0];
    for (const Json& l : t["leaves"])
      if (l["share"].get<double>() > (*leaf)["share"].get<double>()) leaf = &l;
    std::string s = fmt::format("Where: {:.0f} % of the base's squared score on {} is {} ({} of {}). ",
                                100 * (*leaf)["share"].get<double>(), trial, (*leaf)["path"].get<std::string>(),
                                (*leaf)["kind"].get<std::string>(), (*leaf)["channel"].get<std::string>());
    if (!t["cells"].empty()) {
      const Json& c = t["cells"][0];
      s += fmt::format("Of the time series, the largest residual is in {} during {} ({}), {:.0f} % of the squared score. ",
                       c["channel"].get<std::string>(), c["phase"].get<std::string>(), c["band"].get<std::string>(),
                       100 * c["score_share"].get<double>());
    }
    return s;
  }
  return "";
}

std::string summary_text(const Json& j) {
  return where_text(j) + verdict_text(j);
}

}  // namespace

DiagnosisSpec load_diagnosis(const std::string& path) {
  DiagnosisSpec d;
  d.file = path;
  const simulate::ScenarioFile file = simulate::ScenarioFile::load(path, kDiagnosisFormat);
  const Table t(file.root(), "diagnosis");
  t.only({"description", "match", "mechanisms", "trial_specific", "seeds", "budget", "max_rounds", "phases", "acceptance"});
  d.match = beside(t.need("match"), t.string("match"));
  for (const std::string& m : t.strings("mechanisms")) d.mechanism_dirs.push_back(beside(t.need("mechanisms"), m));
  d.trial_specific = t.strings("trial_specific");
  if (t.has("seeds")) {
    d.seeds.clear();
    for (double s : t.numbers("seeds")) {
      if (s < 0 || s != std::floor(s)) t.error("seeds", "seeds must be whole numbers >= 0");
      d.seeds.push_back(static_cast<unsigned>(s));
    }
    if (d.seeds.size() < 2) t.error("seeds", "give at least two seeds: their spread enters the acceptance rule");
  }
  if (t.has("budget")) {
    const Table b = t.table("budget");
    b.only({"fit", "held_out"});
    d.fit_budget = static_cast<long>(b.number_or("fit", static_cast<double>(d.fit_budget)));
    d.held_out_budget = static_cast<long>(b.number_or("held_out", static_cast<double>(d.held_out_budget)));
    if (d.fit_budget < 1 || d.held_out_budget < 1) b.error("fit", "budgets must be >= 1 simulation");
  }
  d.max_rounds = static_cast<unsigned>(t.number_or("max_rounds", d.max_rounds));
  if (t.has("phases")) d.phases = t.strings("phases");
  if (t.has("acceptance")) {
    const Table a = t.table("acceptance");
    a.only({"per_parameter", "min_spread"});
    d.rule.per_parameter = a.number_or("per_parameter", d.rule.per_parameter);
    d.rule.min_spread = a.number_or("min_spread", d.rule.min_spread);
    if (!(d.rule.per_parameter >= 0) || !(d.rule.min_spread >= 0)) a.error("per_parameter", "acceptance numbers must be >= 0");
  }
  return d;
}

std::vector<Mechanism> load_mechanisms(const DiagnosisSpec& d) {
  std::vector<Mechanism> out;
  for (const std::string& dir : d.mechanism_dirs) {
    if (!fs::is_directory(dir)) throw simulate::ScenarioError(fmt::format("{}: mechanisms: no folder {}", d.file, dir));
    std::vector<fs::path> subs;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_directory() && fs::exists(e.path() / "mechanism.toml")) subs.push_back(e.path());
    std::sort(subs.begin(), subs.end());
    for (const fs::path& p : subs) {
      const std::string file = (p / "mechanism.toml").string();
      const simulate::ScenarioFile f = simulate::ScenarioFile::load(file, kMechanismFormat);
      const Table t(f.root(), "mechanism");
      t.only({"description", "signature", "adds_coordinates"});
      Mechanism m;
      m.name = p.filename().string();
      if (m.name == "control")
        throw simulate::ScenarioError(fmt::format("{}: a mechanism cannot be called 'control' (the name of each round's control fit)", file));
      m.dir = fs::absolute(p).lexically_normal().string();
      m.description = t.string("description");
      m.signature = t.string("signature");
      m.adds_coordinates = t.strings("adds_coordinates");
      for (const char* part : {"model.toml", "scenario.toml", "parameters.toml"})
        if (!fs::exists(p / part)) throw simulate::ScenarioError(fmt::format("{}: mechanism '{}' has no {}", file, m.name, part));
      out.push_back(m);
    }
  }
  return out;
}

namespace {

// one diagnosis run: the base, then rounds of candidates, into diagnosis.json
class Diagnosis {
 public:
  Diagnosis(const DiagnosisSpec& d, fit::IslandRunner& runner, const std::string& outdir, bool quiet)
      : d_(d), runner_(runner), out_(fs::absolute(outdir).lexically_normal().string()), quiet_(quiet), library_(load_mechanisms(d)) {
    fs::create_directories(out_);
    j_["diagnosis"] = fs::absolute(d.file).string();
    j_["rule"] = {{"fit", "control fit - candidate fit > spread + per_parameter x new numbers"},
                  {"held_out", "mean held-out (control) - mean held-out (candidate) > spread"},
                  {"control", "the round's base refitted as its candidates are (from its own fit, the same budget), "
                              "without a mechanism"},
                  {"spread", "max(min_spread, the range of the base fit over the seeds)"},
                  {"per_parameter", d.rule.per_parameter}, {"min_spread", d.rule.min_spread},
                  {"seeds", d.seeds}, {"fit_budget", d.fit_budget}, {"held_out_budget", d.held_out_budget}};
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
                  {"held_out", held_out_json(state_.assessed)}, {"held_out_mean", state_.assessed.held_out_mean()}};
    for (const Fit& f : seeds) j_["base"]["seeds"].push_back(f.score);
    LoadedMatch where = load_match_and_model(best.match, {}, {fmt::format("scenario={}/best.toml", best.out)});
    j_["where"] = residuals_json(*where.objective, d_.phases, "2-14,16-26", {}, 10);
    j_["before"] = {{"fit", best.score}, {"held_out_mean", state_.assessed.held_out_mean()}};
  }

  // improvement on the round's control (> 0: better)
  double fit_gain(const Assessed& a) const { return control_.fitted.score - a.fitted.score; }
  double held_gain(const Assessed& a) const { return control_.held_out_mean() - a.held_out_mean(); }

  // a step of a round (a candidate or the control): fitted from the round's base fit, its held-out
  // trials refitted, its simulations counted
  Assessed refit(const std::string& match, const std::string& dir) {
    const std::string from = state_.assessed.fitted.out + "/best.toml";
    const Assessed a =
        assess(runner_, fit(runner_, match, dir + "/fit", d_.fit_budget, d_.seeds.front(), quiet_, from), d_, dir, quiet_);
    simulations_ += a.simulations();
    return a;
  }

  // one candidate: its files, fit, held-out refits and the rule's verdict; its record in `r`
  bool candidate(const Mechanism& mech, unsigned round, const std::string& base_name, Json& r, Assessed& a) {
    const std::string dir = fmt::format("{}/round_{}/{}", out_, round, mech.name);
    const std::string match = write_candidate(state_, base_name, mech, dir);
    a = refit(match, dir);
    const int n = new_numbers(match, state_.assessed.fitted.match);
    const double need_fit = spread_ + d_.rule.per_parameter * n, need_held = spread_;
    const bool ok = fit_gain(a) > need_fit && (a.held_out.empty() || held_gain(a) > need_held);
    say(fmt::format("round {}, {}: fit {:.4f} % ({:+.4f}, needs {:.4f}), held out {:.4f} % ({:+.4f}, needs {:.4f}): {}", round,
                    mech.name, a.fitted.score, -fit_gain(a), need_fit, a.held_out_mean(), -held_gain(a), need_held,
                    ok ? "passes" : "fails"));
    r["candidates"].push_back({{"mechanism", mech.name}, {"description", mech.description}, {"signature", mech.signature},
                               {"new_numbers", n}, {"fit", a.fitted.score}, {"held_out", held_out_json(a)},
                               {"held_out_mean", a.held_out_mean()}, {"fit_improvement", fit_gain(a)}, {"fit_needed", need_fit},
                               {"held_out_improvement", held_gain(a)}, {"held_out_needed", need_held}, {"passed", ok},
                               {"files", dir}});
    return ok;
  }

  // a round over the mechanisms not yet in the base; false when none passes
  bool round(unsigned round) {
    const ModelFacts base_model = model_of(state_.assessed.fitted.match);
    const std::string cdir = fmt::format("{}/round_{}/control", out_, round);
    control_ = refit(write_control(state_, cdir), cdir);
    say(fmt::format("round {}, control: fit {:.4f} %, held out {:.4f} %", round, control_.fitted.score, control_.held_out_mean()));
    Json r = {{"round", round}, {"candidates", Json::array()}, {"skipped", Json::array()},
              {"control", {{"fit", control_.fitted.score}, {"held_out", held_out_json(control_)},
                           {"held_out_mean", control_.held_out_mean()}, {"files", cdir}}}};
    std::vector<std::pair<Assessed, const Mechanism*>> passed;
    for (const Mechanism& mech : library_) {
      if (std::count(state_.accepted.begin(), state_.accepted.end(), mech.name)) continue;
      const bool has = mech.adds_coordinates.empty()
                           ? base_has_scenario(mech, state_.assessed.fitted.match)
                           : std::any_of(mech.adds_coordinates.begin(), mech.adds_coordinates.end(),
                                         [&](const std::string& c) { return base_model.coordinates.count(c) > 0; });
      if (has) {
        r["skipped"].push_back({{"mechanism", mech.name}, {"reason", "the base has it"}});
        continue;
      }
      Assessed a;
      if (candidate(mech, round, base_model.name, r, a)) passed.emplace_back(a, &mech);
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
    // look-alikes: the other passing candidates within the spread of the winner's held-out gain
    r["look_alikes"] = Json::array();
    for (const auto& [a, mech] : passed)
      if (mech != &m && held_gain(win->first) - held_gain(a) <= spread_)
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
  long simulations_ = 0;  // of every fit and refit, read back ones included
  Json j_;
};

}  // namespace

void run_diagnosis(const DiagnosisSpec& d, const std::string& outdir, bool quiet, fit::IslandRunner& runner) {
  Diagnosis(d, runner, outdir, quiet).run();
}

}  // namespace kanegen::cli
