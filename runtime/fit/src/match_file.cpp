// kanegen fit: reading a match file (match_file.h, docs/match-format.md)
#include "kanegen/fit/match_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fnmatch.h>

#include <fmt/format.h>

#include "kanegen/simulate/table_reader.h"

namespace kanegen::fit {
namespace {

namespace fs = std::filesystem;
using simulate::Location;
using simulate::Value;
using simulate::detail::fail;
using simulate::detail::Table;

// a path written in a file, relative to that file
std::string path_from(const Value& v, const std::string& text) {
  if (fs::path(text).is_absolute()) return text;
  return (fs::path(v.at.file).parent_path() / text).lexically_normal().string();
}

std::vector<std::string> strings_or_empty(const Table& t, const char* key) {
  return t.has(key) ? t.strings(key) : std::vector<std::string>{};
}

// entries of [[kind]]: tables with a unique name (a trial's names an output folder: letters, digits, _ . -)
void named(const Value& list, const char* kind, bool folder_name) {
  if (!list.is_array()) fail(list.at, fmt::format("'{}' must be an array of tables ([[{}]])", kind, kind));
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const Value& e = list.items[i];
    const std::string n = e.entry_name();
    if (n.empty()) fail(e.at, fmt::format("[[{}]] #{} needs a name", kind, i + 1));
    if (folder_name && (n.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
                            std::string::npos || n == "." || n == ".."))
      fail(e.at, fmt::format("trial name '{}': letters, digits, '_', '.' and '-' only (it names a folder)", n));
    for (std::size_t j = 0; j < i; ++j)
      if (list.items[j].entry_name() == n) fail(e.at, fmt::format("[[{}]] '{}' appears twice", kind, n));
  }
}

TrialSpec trial(const Value& v) {
  Table t(v, fmt::format("trial '{}'", v.entry_name()));
  t.only({"name", "recording", "fitted", "set"});
  TrialSpec s;
  s.at = v.at;
  s.name = v.entry_name();
  s.recording = path_from(t.need("recording"), t.string("recording"));
  s.fitted = t.boolean_or("fitted", true);
  s.sets = strings_or_empty(t, "set");
  return s;
}

ChannelSpec channel(const Value& v) {
  Table t(v, fmt::format("channel '{}'", v.entry_name()));
  t.only({"name", "simulated", "recorded", "scale", "offset"});
  ChannelSpec c{v.entry_name(), t.string("simulated"), t.strings("recorded"), t.number_or("scale", 1.0),
                t.number_or("offset", 0.0)};
  if (c.recorded.empty()) t.error("recorded", "recorded: one or more recording channels (summed)");
  return c;
}

ScalarSpec scalar(const std::string& name, const Value& v) {
  ScalarSpec s;
  s.name = name;
  if (v.is_number()) {
    s.value = v.number;
    return s;
  }
  Table t(v, fmt::format("scalars.{}", name));
  t.only({"from_event", "to_event", "measure"});
  s.from_events = true;
  s.event_from = t.string("from_event");
  s.event_to = t.string("to_event");
  const std::string measure = t.string_or("measure", "duration");
  if (measure != "duration" && measure != "flight_height")
    t.error("measure", fmt::format("measure '{}': \"duration\" (s) or \"flight_height\" (m, g T^2 / 8)", measure));
  s.flight_height = measure == "flight_height";
  return s;
}

// bounds of one varied number at its scenario value `start`
void bounds(const Table& t, ParameterSpec& p) {
  const int forms = t.has("lower") + t.has("relative") + t.has("delta");
  if (forms != 1) t.error("name", "give one of lower/upper, relative = [a, b] or delta");
  if (t.has("lower")) {
    p.lower = t.number("lower");
    p.upper = t.number("upper");
  } else if (t.has("relative")) {
    const std::vector<double> r = t.numbers("relative");
    if (r.size() != 2) t.error("relative", "relative = [a, b]: the bounds as multiples of the scenario's value");
    p.lower = std::min(r[0] * p.start, r[1] * p.start);
    p.upper = std::max(r[0] * p.start, r[1] * p.start);
  } else {
    const double d = t.number("delta");
    p.lower = p.start - d;
    p.upper = p.start + d;
  }
  if (!(p.lower < p.upper)) t.error("name", fmt::format("'{}': the lower bound {} is not below the upper {}", p.name, p.lower, p.upper));
  if (p.log && !(p.lower > 0)) t.error("log", fmt::format("'{}': a log-scale parameter needs bounds > 0", p.name));
}

// the scenario's numbers matching each [[parameter]]'s name (a glob: * matches any run of
// characters, dots included), in the scenario's order; a number matched twice is an error
void parameters(const Value& list, const simulate::ScenarioFile& scenario, std::vector<ParameterSpec>& out) {
  if (!list.is_array()) fail(list.at, "'parameter' must be an array of tables ([[parameter]])");
  const std::vector<simulate::Parameter> numbers = scenario.parameters();
  for (const Value& e : list.items) {
    Table t(e, "parameter");
    t.only({"name", "lower", "upper", "relative", "delta", "log", "per_trial"});
    const std::string pattern = t.string("name");
    int matched = 0;
    for (const simulate::Parameter& n : numbers) {
      if (fnmatch(pattern.c_str(), n.name.c_str(), 0) != 0) continue;
      ++matched;
      for (const ParameterSpec& o : out)
        if (o.name == n.name) fail(t.need("name").at, fmt::format("'{}' is varied twice (also by an earlier [[parameter]])", n.name));
      ParameterSpec p;
      p.name = n.name;
      p.start = n.value;
      p.log = t.boolean_or("log", false);
      p.per_trial = t.boolean_or("per_trial", false);
      bounds(t, p);
      out.push_back(p);
    }
    if (matched == 0) fail(t.need("name").at, fmt::format("no number of the scenario matches '{}'", pattern));
  }
}

OptimiserSpec optimiser(const Table& t) {
  t.only({"algorithm", "population", "islands", "generations_per_round", "budget", "seed", "restart_after", "polish",
          "polish_budget", "target", "sigma0", "first_population", "start_spread"});
  OptimiserSpec o;
  o.algorithm = t.string_or("algorithm", o.algorithm);
  const char* known[] = {"sga", "cmaes", "sade", "de1220", "pso_gen", "simulated_annealing"};
  if (std::find(std::begin(known), std::end(known), o.algorithm) == std::end(known))
    t.error("algorithm", fmt::format("unknown algorithm '{}' (sga, cmaes, sade, de1220, pso_gen, simulated_annealing)",
                                     o.algorithm));
  auto whole = [&](const char* key, double dflt, double least) {
    const double v = t.number_or(key, dflt);
    if (v != std::floor(v) || v < least) t.error(key, fmt::format("'{}' must be a whole number >= {}", key, least));
    return v;
  };
  // pagmo's least population per algorithm
  const double least = o.algorithm == "cmaes" ? 5 : (o.algorithm == "sade" || o.algorithm == "de1220") ? 7 : 2;
  o.population = static_cast<unsigned>(whole("population", o.population, least));
  o.islands = static_cast<unsigned>(whole("islands", o.islands, 1));
  o.generations_per_round = static_cast<unsigned>(whole("generations_per_round", o.generations_per_round, 1));
  o.budget = static_cast<long>(whole("budget", static_cast<double>(o.budget), 1));
  o.seed = static_cast<unsigned>(whole("seed", o.seed, 0));
  o.restart_after = static_cast<unsigned>(whole("restart_after", o.restart_after, 0));
  o.polish = t.string_or("polish", "");
  if (!o.polish.empty() && o.polish != "compass_search" && o.polish != "levenberg_marquardt")
    t.error("polish", "polish must be \"compass_search\" or \"levenberg_marquardt\"");
  o.polish_budget = static_cast<long>(whole("polish_budget", static_cast<double>(o.polish_budget), 1));
  o.target = t.number_or("target", 0.0);
  o.sigma0 = t.number_or("sigma0", o.sigma0);
  if (t.has("sigma0") && o.algorithm != "cmaes") t.error("sigma0", "sigma0 is a setting of cmaes only");
  if (!(o.sigma0 > 0 && o.sigma0 <= 1)) t.error("sigma0", "sigma0 must be in (0, 1] (a fraction of each range)");
  o.first_population = t.string_or("first_population", o.first_population);
  if (o.first_population != "uniform" && o.first_population != "around_start")
    t.error("first_population", "first_population must be \"uniform\" or \"around_start\"");
  o.start_spread = t.number_or("start_spread", o.start_spread);
  if (t.has("start_spread") && o.first_population != "around_start")
    t.error("start_spread", "start_spread needs first_population = \"around_start\"");
  if (!(o.start_spread > 0 && o.start_spread <= 1)) t.error("start_spread", "start_spread must be in (0, 1] (a fraction of each range)");
  return o;
}

}  // namespace

MatchSpec load_match(const std::string& path, const std::vector<std::string>& match_sets,
                     const std::vector<std::string>& scenario_sets) {
  MatchSpec m;
  m.file = path;
  m.tree = simulate::ScenarioFile::load(path, kMatchFormat);
  for (const std::string& a : match_sets) m.tree.set(a);
  const Table root(m.tree.root(), "match");
  root.only({"description", "scenario", "set", "time_zero_event", "time_end_event", "trial", "channel", "scalars", "parameter", "score",
             "optimiser"});
  m.scenario = path_from(root.need("scenario"), root.string("scenario"));
  m.sets = strings_or_empty(root, "set");
  m.sets.insert(m.sets.end(), scenario_sets.begin(), scenario_sets.end());
  m.time_zero_event = root.string_or("time_zero_event", m.time_zero_event);
  m.time_end_event = root.string_or("time_end_event", "");
  for (const char* key : {"trial", "channel", "parameter"})
    if (!root.has(key)) fail(root.value().at, fmt::format("missing [[{}]]", key));
  named(root.need("trial"), "trial", true);
  named(root.need("channel"), "channel", false);
  for (const Value& v : root.need("trial").items) m.trials.push_back(trial(v));
  if (std::none_of(m.trials.begin(), m.trials.end(), [](const TrialSpec& t) { return t.fitted; }))
    fail(root.need("trial").at, "no trial is fitted (fitted = true)");
  for (const Value& v : root.need("channel").items) m.channels.push_back(channel(v));
  if (root.has("scalars"))
    for (const auto& [k, v] : root.table("scalars").value().fields) m.scalars.push_back(scalar(k, v));
  simulate::ScenarioFile scenario = simulate::ScenarioFile::load(m.scenario);
  for (const std::string& a : m.sets) scenario.set(a);
  parameters(root.need("parameter"), scenario, m.parameters);
  m.score = root.need("score");
  m.optimiser = root.has("optimiser") ? optimiser(root.table("optimiser")) : OptimiserSpec{};
  return m;
}

}  // namespace kanegen::fit
