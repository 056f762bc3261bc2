// kanegen diagnose: the steps of a diagnosis (diagnosis_steps.h)
#include "diagnosis_steps.h"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "kanegen/atomic_file.h"
#include "kanegen/fit/match_file.h"
#include "match_runner.h"

namespace kanegen::cli::diagnosis {
namespace {

namespace fs = std::filesystem;

bool matches_any(const std::vector<std::string>& patterns, const std::string& name) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return fnmatch(p.c_str(), name.c_str(), 0) == 0; });
}

// a step's earlier result is stale when its match file or its base's fit is newer than it
bool stale(const std::string& score, const std::string& match, const std::string& base_best) {
  std::error_code ec;
  const auto done = fs::last_write_time(score, ec);
  if (ec) return true;
  for (const std::string& input : {match, base_best})
    if (!input.empty() && fs::exists(input, ec) && fs::last_write_time(input, ec) > done) return true;
  return false;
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

}  // namespace

std::string beside(const simulate::Value& v, const std::string& text) {
  return fs::absolute(fs::path(v.at.file).parent_path() / text).lexically_normal().string();
}

std::string quoted(const std::string& s) { return Json(s).dump(); }

std::string quoted_list(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quoted(v[i]);
  return s + "]";
}

Json read_json(const std::string& path) {
  std::ifstream f(path);
  return Json::parse(f);
}

Fit fit(fit::IslandRunner& runner, const std::string& match, const std::string& out, long budget, unsigned seed,
        bool quiet, const std::string& base_best) {
  // nothing to vary (a mechanism with no new numbers, screened): scored once at its start, as
  // kanegen match refuses such a match
  if (fit::load_match(match).parameters.empty()) {
    const LoadedMatch m = load_match_and_model(match, {}, {});
    return {match, out, m.objective->fitness({}), 1};
  }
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

namespace {
double range(const std::vector<double>& v) {
  if (v.empty()) return 0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}
}  // namespace

double Assessed::seed_range() const { return range(seed_scores); }
double Assessed::held_out_seed_range() const { return range(held_out_seed_means); }

double Assessed::held_out_mean() const {
  double s = 0;
  for (const auto& [k, v] : held_out) s += v;
  return held_out.empty() ? 0.0 : s / held_out.size();
}

std::string seed_fit_dir(const std::string& dir, const DiagnosisSpec& d, std::size_t k) {
  return k == 0 ? dir + "/fit" : fmt::format("{}/fit_seed_{}", dir, d.seeds[k]);
}

Assessed assess(fit::IslandRunner& runner, const Fit& f, const DiagnosisSpec& d, const std::string& dir, bool quiet) {
  Assessed a{f, {}, 0, {}, 0, {}};
  const fit::MatchSpec m = fit::load_match(f.match);
  std::vector<double> sums(d.held_out_seeds, 0.0);
  for (const fit::TrialSpec& t : m.trials) {
    if (t.fitted) continue;
    const std::string hd = dir + "/held_out_" + t.name;
    const std::string file = write_held_out_match(f, m, t, d.trial_specific, hd);
    for (std::size_t k = 0; k < d.held_out_seeds; ++k) {
      const Fit h = fit(runner, file, seed_fit_dir(hd, d, k), d.held_out_budget, d.seeds[k], quiet, f.out + "/best.toml");
      a.held_out[t.name] = k == 0 ? h.score : std::min(a.held_out[t.name], h.score);
      a.held_out_simulations += h.simulations;
      sums[k] += h.score;
    }
  }
  if (!a.held_out.empty())
    for (double s : sums) a.held_out_seed_means.push_back(s / static_cast<double>(a.held_out.size()));
  return a;
}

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

std::string write_screening(const std::string& candidate_match, const std::string& base_match,
                            const std::vector<std::string>& couples, const std::string& dir) {
  // the coupled numbers of the base by name, with the candidate's bounds for them
  std::string coupled;
  const fit::MatchSpec base = fit::load_match(base_match);
  const std::vector<std::string> base_entries = parameter_entries(base);
  std::set<std::string> base_names;
  for (const fit::ParameterSpec& p : base.parameters) base_names.insert(p.name);
  for (const fit::ParameterSpec& p : fit::load_match(candidate_match).parameters)
    if (base_names.count(p.name) && matches_any(couples, p.name))
      coupled += fmt::format("\n[[parameter]]\nname = {}\nlower = {}\nupper = {}\nlog = {}\nper_trial = {}\n",
                             quoted(p.name), p.lower, p.upper, p.log, p.per_trial);
  fs::create_directories(dir);
  write_step_file(dir + "/match.toml",
                  fmt::format("# kanegen diagnose: the candidate screened: only its new numbers varied{}, from the base's fit\n"
                              "format = \"kanegen.match/1\"\ninclude = {}\n\n[remove]\nparameter = {}\n{}",
                              coupled.empty() ? "" : " and the base's numbers it couples to",
                              quoted_list({fs::absolute(candidate_match).string()}), quoted_list(base_entries), coupled));
  return dir + "/match.toml";
}

std::string write_control(const State& s, const std::string& dir) {
  fs::create_directories(dir);
  write_step_file(dir + "/match.toml",
                  fmt::format("# kanegen diagnose: the base match refitted from the base's fit, no mechanism\n"
                              "format = \"kanegen.match/1\"\ninclude = {}\nscenario = {}\n\n{}",
                              quoted_list({fs::absolute(s.assessed.fitted.match).string()}),
                              quoted(s.assessed.fitted.out + "/best.toml"), kSearchAboutTheStart));
  return dir + "/match.toml";
}

ModelFacts model_of(const std::string& match) {
  LoadedMatch m = load_match_and_model(match, {}, {});
  const auto& q = m.model.model->q_names();
  return {m.model.model->name(), {q.begin(), q.end()}};
}

bool base_has(const Mechanism& mech, const ModelFacts& base_model, const std::string& base_match) {
  const fit::MatchSpec match = fit::load_match(base_match);
  for (const std::string& n : mech.frees)
    if (std::none_of(match.parameters.begin(), match.parameters.end(), [&](const auto& p) { return p.name == n; }))
      return false;
  if (!mech.adds_coordinates.empty())
    return std::any_of(mech.adds_coordinates.begin(), mech.adds_coordinates.end(),
                       [&](const std::string& c) { return base_model.coordinates.count(c) > 0; });
  const std::string scenario = fs::absolute(match.scenario).string();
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

}  // namespace kanegen::cli::diagnosis
