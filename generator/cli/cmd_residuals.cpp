// kanegen residuals MATCH.toml [--match-set scenario=OUTDIR/best.toml] [--phase NAME=FROM:TO ...]
//   [--bands 2-14,16-26] [--state PATTERN ...] [--top N] [-o FILE]
// where the match's simulation at the scenario's values differs from each trial's recording
// (docs/residuals.md): the residual by channel, phase and band, with the score shares and the
// statistics that locate a missing mechanism, and the fit's symptoms (numbers at their bounds,
// active penalties), as JSON.
#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "kanegen/atomic_file.h"
#include "kanegen/fit/residuals.h"
#include "kanegen/fit/score_file.h"
#include "match_runner.h"

namespace kanegen::cli {
namespace {

struct Opts {
  std::string match, out;
  std::vector<std::string> sets, match_sets, phases, states;
  std::string bands = "2-14,16-26";
  std::size_t top = 20;
};

// a time series column as a Series
fit::Series column_of(const simulate::SimulationResult& r, std::size_t k) {
  fit::Series s;
  for (const auto& row : r.rows) s.t.push_back(row[0]), s.v.push_back(row[k]);
  return s;
}

// a phase boundary: seconds, "end", or min(COLUMN) / max(COLUMN): the time of the column's extreme
double boundary(const std::string& text, const simulate::SimulationResult& r, const std::string& phase) {
  if (text == "end") return r.rows.empty() ? 0.0 : r.rows.back()[0] + 1e-9;
  for (const char* f : {"min(", "max("}) {
    if (text.rfind(f, 0) == 0 && text.back() == ')') {
      const std::string col = text.substr(4, text.size() - 5);
      for (std::size_t k = 0; k < r.columns.size(); ++k)
        if (r.columns[k] == col) {
          std::size_t best = 0;
          for (std::size_t i = 0; i < r.rows.size(); ++i)
            if ((f[1] == 'i') ? r.rows[i][k] < r.rows[best][k] : r.rows[i][k] > r.rows[best][k]) best = i;
          return r.rows[best][0];
        }
      throw std::runtime_error(fmt::format("--phase {}: the simulation has no column '{}'", phase, col));
    }
  }
  char* end = nullptr;
  const double t = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(t))
    throw std::runtime_error(fmt::format("--phase {}: '{}' is not a time (s), end, min(COLUMN) or max(COLUMN)", phase, text));
  return t;
}

std::vector<fit::PhaseSpec> phases_of(const std::vector<std::string>& texts, const simulate::SimulationResult& r) {
  std::vector<fit::PhaseSpec> out;
  for (const std::string& a : texts) {
    const auto eq = a.find('='), colon = a.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos)
      throw std::runtime_error(fmt::format("--phase '{}': expected NAME=FROM:TO", a));
    const std::string name = a.substr(0, eq);
    out.push_back({name, boundary(a.substr(eq + 1, colon - eq - 1), r, a), boundary(a.substr(colon + 1), r, a)});
  }
  return out;
}

// the fit's symptoms: varied numbers within 1 % of the range from a bound (in the searched
// coordinate: log for log-scale numbers)
nlohmann::ordered_json at_bounds(const fit::MatchSpec& m) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const fit::ParameterSpec& p : m.parameters) {
    auto c = [&](double v) { return p.log ? std::log(v) : v; };
    const double lo = c(p.lower), hi = c(p.upper), x = c(std::clamp(p.start, p.lower, p.upper));
    const double tol = 0.01 * (hi - lo);
    if (x - lo <= tol || hi - x <= tol)
      out.push_back({{"name", p.name}, {"value", p.start}, {"bound", x - lo <= tol ? "lower" : "upper"},
                     {"lower", p.lower}, {"upper", p.upper}});
  }
  return out;
}

void run(const Opts& o) {
  LoadedMatch m = load_match_and_model(o.match, o.sets, o.match_sets);
  const std::string text = residuals_json(*m.objective, o.phases, o.bands, o.states, o.top).dump(2) + "\n";
  if (o.out.empty()) fmt::print("{}", text);
  else write_file_atomically(o.out, text);
}

}  // namespace

nlohmann::ordered_json residuals_json(const fit::Objective& obj, const std::vector<std::string>& phases,
                                      const std::string& bands, const std::vector<std::string>& state_patterns,
                                      std::size_t top) {
  const fit::ScoreDefinition def = fit::read_score(obj.spec().score);
  fit::ResidualOptions ro;
  for (const signal::Band& b : signal::parse_bands(bands)) ro.bands.push_back(b);
  nlohmann::ordered_json j;
  j["at_bounds"] = at_bounds(obj.spec());
  const std::vector<double> x = obj.problem().start;
  for (std::size_t k = 0; k < obj.spec().trials.size(); ++k) {
    const fit::TrialEvaluation e = obj.evaluate(x, k);
    nlohmann::ordered_json t;
    t["total"] = e.score.total;
    if (e.failed) {
      t["error"] = e.error;
      j["trials"][e.trial] = t;
      continue;
    }
    ro.phases = phases_of(phases, e.result);
    std::map<std::string, fit::Series> states;
    for (std::size_t c = 1; c < e.result.columns.size(); ++c) {
      const std::string& name = e.result.columns[c];
      const bool wanted = state_patterns.empty() ||
                          std::any_of(state_patterns.begin(), state_patterns.end(),
                                      [&](const std::string& p) { return fnmatch(p.c_str(), name.c_str(), 0) == 0; });
      if (wanted) states[name] = column_of(e.result, c);
    }
    const fit::ResidualReport rep = fit::analyse_residuals(def, e.score, e.comparison, states, ro);
    nlohmann::ordered_json active = nlohmann::ordered_json::array();
    for (const fit::PenaltyValue& p : e.score.penalties)
      if (p.value > 0) active.push_back({{"name", p.name}, {"measured", p.measured}, {"value", p.value}});
    t["match"] = e.score.match;
    t["active_penalties"] = active;
    t["phases"] = nlohmann::ordered_json::array();
    for (const fit::PhaseSpec& p : ro.phases) t["phases"].push_back({{"name", p.name}, {"from_s", p.from_s}, {"to_s", p.to_s}});
    t.update(fit::to_json(rep, top));
    j["trials"][e.trial] = t;
  }
  return j;
}

void add_residuals_command(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("residuals", "where a match's simulation differs from its recordings: channel, phase, band (JSON)");
  cmd->add_option("MATCH", o->match, "match file (.toml); --match-set scenario=OUTDIR/best.toml for a fit")->required();
  cmd->add_option("--phase", o->phases, "NAME=FROM:TO, boundaries in s, end, min(COLUMN) or max(COLUMN)")->take_all();
  cmd->add_option("--bands", o->bands, "frequency bands (Hz), e.g. 2-14,16-26");
  cmd->add_option("--state", o->states, "time-series columns to correlate with (glob patterns; default all)")->take_all();
  cmd->add_option("--top", o->top, "cells listed, largest score share first (0: all; default 20)");
  cmd->add_option("-o,--out", o->out, "write the JSON here (atomically) instead of to stdout");
  cmd->add_option("--set", o->sets, "name=value: a number of the scenario")->take_all();
  cmd->add_option("--match-set", o->match_sets, "name=value: a value of the match file")->take_all();
  cmd->callback([o]() { run(*o); });
}

}  // namespace kanegen::cli
