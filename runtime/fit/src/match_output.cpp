// kanegen fit: a match's output folder (match_output.h)
#include "kanegen/fit/match_output.h"

#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "kanegen/atomic_file.h"
#include "kanegen/fit/overlay.h"
#include "kanegen/fit/score_json.h"

namespace kanegen::fit {
namespace {

namespace fs = std::filesystem;

std::string overlay_for(const Objective& o, const std::vector<double>& x, std::size_t trial, const fs::path& dir,
                        double score) {
  const MatchSpec& m = o.spec();
  std::vector<std::string> sets = m.sets;
  sets.insert(sets.end(), m.trials[trial].sets.begin(), m.trials[trial].sets.end());
  const std::string include = fs::relative(fs::absolute(m.scenario), fs::absolute(dir)).string();
  const simulate::ScenarioFile base = simulate::ScenarioFile::load(m.scenario);
  return scenario_overlay(base, include, sets, o.values(x, trial),
                          fmt::format("fitted by kanegen match {} (trial '{}': score {:.6g})", m.file,
                                      m.trials[trial].name, score));
}

std::string convergence_csv(const OptimiserResult& r) {
  std::string s = "round,simulations,best_score,wall_s\n";
  for (const RoundReport& c : r.convergence) s += fmt::format("{},{},{:.17g},{:.3f}\n", c.round, c.evaluations, c.best, c.wall_s);
  return s;
}

}  // namespace

std::string comparison_csv(const Comparison& c) {
  std::string s = "time_s";
  std::size_t n = 0;
  for (const auto& [name, pair] : c.channels) {
    s += "," + name + "_simulated," + name + "_recorded";
    n = std::max(n, pair.first.t.size());
  }
  s += "\n";
  for (std::size_t k = 0; k < n; ++k) {
    bool first = true;
    for (const auto& [name, pair] : c.channels) {
      if (first) s += k < pair.first.t.size() ? fmt::format("{:.12g}", pair.first.t[k]) : "";
      first = false;
      if (k < pair.first.t.size()) s += fmt::format(",{:.12g},{:.12g}", pair.first.v[k], pair.second.v[k]);
      else s += ",,";
    }
    s += "\n";
  }
  return s;
}

void write_match_outputs(const Objective& o, const OptimiserResult& r, const std::string& outdir) {
  const fs::path out = outdir;
  fs::create_directories(out);
  nlohmann::ordered_json all;
  double sum = 0;
  int fitted = 0;
  bool first_fitted = true;
  for (std::size_t k = 0; k < o.spec().trials.size(); ++k) {
    const TrialEvaluation e = o.evaluate(r.best_x, k);
    const fs::path dir = out / e.trial;
    fs::create_directories(dir);
    nlohmann::ordered_json j = e.failed ? nlohmann::ordered_json{{"total", e.score.total}, {"error", e.error}}
                                        : to_json(e.score);
    j["fitted"] = e.fitted;
    write_file_atomically((dir / "score.json").string(), j.dump(2) + "\n");
    write_file_atomically((dir / "best.toml").string(), overlay_for(o, r.best_x, k, dir, e.score.total));
    if (!e.failed) {
      simulate::write_summary(e.result, (dir / "summary.json").string());
      simulate::write_timeseries(e.result, (dir / "timeseries.csv").string());
      write_file_atomically((dir / "comparison.csv").string(), comparison_csv(e.comparison));
    }
    all["trials"][e.trial] = {{"fitted", e.fitted}, {"total", e.score.total}, {"match", e.score.match},
                              {"penalty", e.score.penalty}, {"failed", e.failed}};
    nlohmann::ordered_json values;
    for (const auto& [n, v] : o.values(r.best_x, k)) values[n] = v;
    all["trials"][e.trial]["values"] = values;
    if (e.fitted) {
      sum += e.score.total;
      ++fitted;
      if (first_fitted) write_file_atomically((out / "best.toml").string(), overlay_for(o, r.best_x, k, out, e.score.total));
      first_fitted = false;
    }
  }
  all["fitted_mean"] = fitted ? sum / fitted : 0.0;
  all["simulations"] = r.evaluations;
  all["rounds"] = r.rounds;
  all["failed_simulations"] = o.failures();
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < o.spec().parameters.size(); ++i) params.push_back(o.spec().parameters[i].name);
  all["parameters"] = params;
  write_file_atomically((out / "score.json").string(), all.dump(2) + "\n");
  write_file_atomically((out / "convergence.csv").string(), convergence_csv(r));
}

}  // namespace kanegen::fit
