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
};

// run `match` into `out` unless its score.json is there (then read back)
Fit fit(const std::string& match, const std::string& out, long budget, unsigned seed, bool quiet) {
  if (!fs::exists(out + "/score.json")) {
    MatchOptions o;
    o.match = match;
    o.out = out;
    o.budget = budget;
    o.seed = seed;
    o.resume = true;
    o.quiet = true;
    o.silent = quiet;
    auto runner = fit::thread_runner();
    optimise_and_write(o, *runner);
  } else if (!quiet) {
    fmt::print("{}: done before, read back\n", out);
  }
  return {match, out, read_json(out + "/score.json")["fitted_mean"].get<double>()};
}

// the names of a match's [[parameter]] entries (patterns as written)
std::vector<std::string> parameter_entries(const fit::MatchSpec& m) {
  std::vector<std::string> out;
  if (const simulate::Value* p = m.tree.root().get("parameter"))
    for (const simulate::Value& e : p->items) out.push_back(e.entry_name());
  return out;
}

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
                              "[remove]\ntrial = {}\nparameter = {}\n\n[[trial]]\nname = {}\nrecording = {}\n\n"
                              "[optimiser]\nfirst_population = \"around_start\"\nstart_spread = 0.05\n",
                              t.name, f.out, quoted(fs::absolute(f.match).string()), quoted(f.out + "/best.toml"),
                              quoted_list(sets), quoted_list(names), quoted_list(physical), quoted(t.name),
                              quoted(fs::absolute(t.recording).string()));
  fs::create_directories(dir);
  write_file_atomically(dir + "/match.toml", s);
  return dir + "/match.toml";
}

// a fit and its held-out refits
struct Assessed {
  Fit fitted;
  std::map<std::string, double> held_out;  // trial -> score after its refit
  double held_out_mean() const {
    double s = 0;
    for (const auto& [k, v] : held_out) s += v;
    return held_out.empty() ? 0.0 : s / held_out.size();
  }
};

Assessed assess(const Fit& f, const DiagnosisSpec& d, const std::string& dir, bool quiet) {
  Assessed a{f, {}};
  const fit::MatchSpec m = fit::load_match(f.match);
  for (const fit::TrialSpec& t : m.trials) {
    if (t.fitted) continue;
    const std::string hd = dir + "/held_out_" + t.name;
    const std::string file = write_held_out_match(f, m, t, d.trial_specific, hd);
    a.held_out[t.name] = fit(file, hd + "/fit", d.held_out_budget, d.seeds.front(), quiet).score;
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
  write_file_atomically(dir + "/model.toml",
                        fmt::format("# kanegen diagnose: {} with the mechanism '{}' ({})\nname = {}\ninclude = {}\n",
                                    s.model, mech.name, mech.dir, quoted(base_name + "_" + mech.name),
                                    quoted_list({s.model, mech.dir + "/model.toml"})));
  write_file_atomically(dir + "/scenario.toml",
                        fmt::format("# kanegen diagnose: the fitted base with the mechanism '{}'\n"
                                    "format = \"kanegen.scenario/1\"\ninclude = {}\n\n[model]\nfile = \"model.toml\"\n",
                                    mech.name, quoted_list({s.assessed.fitted.out + "/best.toml", mech.dir + "/scenario.toml"})));
  write_file_atomically(dir + "/match.toml",
                        fmt::format("# kanegen diagnose: the base match with the mechanism '{}' and its numbers,\n"
                                    "# from the base's fit\nformat = \"kanegen.match/1\"\ninclude = {}\nscenario = \"scenario.toml\"\n\n"
                                    "[optimiser]\nfirst_population = \"around_start\"\nstart_spread = 0.05\n",
                                    mech.name, quoted_list({fs::absolute(s.assessed.fitted.match).string(), mech.dir + "/parameters.toml"})));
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
  std::string text = fmt::format("The base model lacks {}. Adding it lowers the score on the fitted trial from {:.3f} % to {:.3f} % "
                                 "and on the held-out trials from {:.3f} % to {:.3f} %.",
                                 list, before["fit"].get<double>(), after["fit"].get<double>(),
                                 before["held_out_mean"].get<double>(), after["held_out_mean"].get<double>());
  for (const Json& r : j["rounds"])
    for (const Json& l : r.value("look_alikes", Json::array()))
      text += fmt::format(" In round {}, {} did as well within the seed spread (held out {:+.3f}): the data do not tell it from {}.",
                          r["round"].get<int>(), l["mechanism"].get<std::string>(), -l["held_out_improvement"].get<double>(),
                          r["accepted"].get<std::string>());
  return text + "\n";
}

// the largest cell of the base's residuals, in words
std::string where_text(const Json& j) {
  for (const auto& [trial, t] : j["where"]["trials"].items()) {
    if (!t.contains("cells") || t["cells"].empty()) continue;
    const Json& c = t["cells"][0];
    return fmt::format("Where: the base's largest residual on {} is in {} during {} ({}), {:.0f} % of the squared score. ", trial,
                       c["channel"].get<std::string>(), c["phase"].get<std::string>(), c["band"].get<std::string>(),
                       100 * c["score_share"].get<double>());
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

void run_diagnosis(const DiagnosisSpec& d, const std::string& outdir, bool quiet) {
  const std::string out = fs::absolute(outdir).lexically_normal().string();
  fs::create_directories(out);
  const std::vector<Mechanism> library = load_mechanisms(d);
  auto say = [&](const std::string& s) {
    if (!quiet) fmt::print("{}\n", s);
    std::fflush(stdout);
  };
  Json j;
  j["diagnosis"] = fs::absolute(d.file).string();
  j["rule"] = {{"fit", "base fit - candidate fit > spread + per_parameter x new numbers"},
               {"held_out", "mean held-out (base) - mean held-out (candidate) > spread"},
               {"spread", "max(min_spread, the range of the base fit over the seeds)"},
               {"per_parameter", d.rule.per_parameter}, {"min_spread", d.rule.min_spread},
               {"seeds", d.seeds}, {"fit_budget", d.fit_budget}, {"held_out_budget", d.held_out_budget}};

  // the base: one fit per seed (their spread), the best one's held-out refits
  std::vector<Fit> seeds;
  for (unsigned s : d.seeds) {
    seeds.push_back(fit(d.match, fmt::format("{}/base/seed_{}", out, s), d.fit_budget, s, quiet));
    say(fmt::format("base, seed {}: {:.4f} %", s, seeds.back().score));
  }
  const auto best = std::min_element(seeds.begin(), seeds.end(), [](const Fit& a, const Fit& b) { return a.score < b.score; });
  double lo = seeds.front().score, hi = lo;
  for (const Fit& f : seeds) lo = std::min(lo, f.score), hi = std::max(hi, f.score);
  const double spread = std::max(d.rule.min_spread, hi - lo);
  State state;
  {
    const fit::MatchSpec m = fit::load_match(d.match);
    state.model = fs::absolute(simulate::scenario_model(simulate::ScenarioFile::load(m.scenario)).file).string();
  }
  state.assessed = assess(*best, d, out + "/base", quiet);
  say(fmt::format("base: fit {:.4f} %, held out {:.4f} %, seed spread {:.4f}", best->score, state.assessed.held_out_mean(), spread));
  j["base"] = {{"model", state.model}, {"fit", best->score}, {"seeds", Json::array()}, {"spread", spread},
               {"held_out", held_out_json(state.assessed)}, {"held_out_mean", state.assessed.held_out_mean()}};
  for (const Fit& f : seeds) j["base"]["seeds"].push_back(f.score);
  {
    LoadedMatch where = load_match_and_model(best->match, {}, {fmt::format("scenario={}/best.toml", best->out)});
    j["where"] = residuals_json(*where.objective, d.phases, "2-14,16-26", {}, 10);
  }
  j["before"] = {{"fit", best->score}, {"held_out_mean", state.assessed.held_out_mean()}};
  j["rounds"] = Json::array();
  j["accepted"] = Json::array();

  std::set<std::string> done;
  for (unsigned round = 1; round <= d.max_rounds; ++round) {
    const ModelFacts base_model = model_of(state.assessed.fitted.match);
    const std::set<std::string>& have = base_model.coordinates;
    Json r = {{"round", round}, {"candidates", Json::array()}, {"skipped", Json::array()}};
    std::vector<std::pair<Assessed, const Mechanism*>> passed;
    for (const Mechanism& mech : library) {
      if (done.count(mech.name)) continue;
      if (std::any_of(mech.adds_coordinates.begin(), mech.adds_coordinates.end(), [&](const std::string& c) { return have.count(c) > 0; })) {
        r["skipped"].push_back({{"mechanism", mech.name}, {"reason", "the base has it"}});
        continue;
      }
      const std::string dir = fmt::format("{}/round_{}/{}", out, round, mech.name);
      const std::string match = write_candidate(state, base_model.name, mech, dir);
      const Assessed a = assess(fit(match, dir + "/fit", d.fit_budget, d.seeds.front(), quiet), d, dir, quiet);
      const int n = new_numbers(match, state.assessed.fitted.match);
      const double dfit = state.assessed.fitted.score - a.fitted.score;
      const double dheld = state.assessed.held_out_mean() - a.held_out_mean();
      const double need_fit = spread + d.rule.per_parameter * n, need_held = spread;
      const bool ok = dfit > need_fit && (a.held_out.empty() || dheld > need_held);
      say(fmt::format("round {}, {}: fit {:.4f} % ({:+.4f}, needs {:.4f}), held out {:.4f} % ({:+.4f}, needs {:.4f}): {}", round,
                      mech.name, a.fitted.score, -dfit, need_fit, a.held_out_mean(), -dheld, need_held, ok ? "passes" : "fails"));
      r["candidates"].push_back({{"mechanism", mech.name}, {"description", mech.description}, {"signature", mech.signature},
                                 {"new_numbers", n}, {"fit", a.fitted.score}, {"held_out", held_out_json(a)},
                                 {"held_out_mean", a.held_out_mean()}, {"fit_improvement", dfit}, {"fit_needed", need_fit},
                                 {"held_out_improvement", dheld}, {"held_out_needed", need_held}, {"passed", ok},
                                 {"files", dir}});
      if (ok) passed.emplace_back(a, &mech);
    }
    if (passed.empty()) {
      r["accepted"] = nullptr;
      j["rounds"].push_back(r);
      break;
    }
    auto win = std::max_element(passed.begin(), passed.end(), [&](const auto& a, const auto& b) {
      return (state.assessed.held_out_mean() - a.first.held_out_mean()) < (state.assessed.held_out_mean() - b.first.held_out_mean());
    });
    const Mechanism& m = *win->second;
    r["accepted"] = m.name;
    // look-alikes: other passing candidates whose held-out improvement is within the spread of the
    // winner's: the data do not tell them apart
    r["look_alikes"] = Json::array();
    const double win_held = state.assessed.held_out_mean() - win->first.held_out_mean();
    for (const auto& [a, mech] : passed)
      if (mech != win->second && win_held - (state.assessed.held_out_mean() - a.held_out_mean()) <= spread)
        r["look_alikes"].push_back({{"mechanism", mech->name}, {"held_out_improvement", state.assessed.held_out_mean() - a.held_out_mean()}});
    j["rounds"].push_back(r);
    j["accepted"].push_back({{"mechanism", m.name}, {"round", round}, {"files", fmt::format("{}/round_{}/{}", out, round, m.name)},
                             {"fit", win->first.fitted.score}, {"held_out_mean", win->first.held_out_mean()}});
    done.insert(m.name);
    state.model = fmt::format("{}/round_{}/{}/model.toml", out, round, m.name);
    state.assessed = win->first;
    state.accepted.push_back(m.name);
    say(fmt::format("round {}: accepted {}", round, m.name));
  }
  j["after"] = {{"fit", state.assessed.fitted.score}, {"held_out_mean", state.assessed.held_out_mean()},
                {"held_out", held_out_json(state.assessed)}, {"fit_files", state.assessed.fitted.out}};
  j["summary"] = summary_text(j);
  write_file_atomically(out + "/diagnosis.json", j.dump(2) + "\n");
  write_file_atomically(out + "/summary.txt", j["summary"].get<std::string>());
  fmt::print("{}", j["summary"].get<std::string>());
}

}  // namespace kanegen::cli
