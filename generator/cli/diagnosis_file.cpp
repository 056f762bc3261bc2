// kanegen diagnose: the diagnosis file and the mechanism library (diagnosis.h)
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "diagnosis.h"
#include "diagnosis_steps.h"
#include "kanegen/simulate/table_reader.h"

namespace kanegen::cli {
namespace {
namespace fs = std::filesystem;
using diagnosis::beside;
using simulate::detail::Table;
}  // namespace

DiagnosisSpec load_diagnosis(const std::string& path) {
  DiagnosisSpec d;
  d.file = path;
  const simulate::ScenarioFile file = simulate::ScenarioFile::load(path, kDiagnosisFormat);
  const Table t(file.root(), "diagnosis");
  t.only({"description", "match", "mechanisms", "trial_specific", "seeds", "candidate_seeds", "held_out_seeds", "budget",
          "max_rounds", "phases", "acceptance", "screening"});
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
  // how many of the seeds, from the first
  auto first_seeds = [&](const char* key, std::size_t dflt) {
    if (!t.has(key)) return dflt;
    const double n = t.number(key);
    if (n < 1 || n > static_cast<double>(d.seeds.size()) || n != std::floor(n))
      t.error(key, fmt::format("{} must be a whole number from 1 to the {} seeds", key, d.seeds.size()));
    return static_cast<std::size_t>(n);
  };
  d.candidate_seeds = first_seeds("candidate_seeds", d.seeds.size());
  d.held_out_seeds = first_seeds("held_out_seeds", 1);
  if (t.has("budget")) {
    const Table b = t.table("budget");
    b.only({"fit", "held_out"});
    d.fit_budget = static_cast<long>(b.number_or("fit", static_cast<double>(d.fit_budget)));
    d.held_out_budget = static_cast<long>(b.number_or("held_out", static_cast<double>(d.held_out_budget)));
    if (d.fit_budget < 1 || d.held_out_budget < 1) b.error("fit", "budgets must be >= 1 simulation");
  }
  if (t.has("screening")) {
    const Table sc = t.table("screening");
    sc.only({"budget", "leaders"});
    d.screening_budget = static_cast<long>(sc.number("budget"));
    const double leaders = sc.number_or("leaders", static_cast<double>(d.screening_leaders));
    if (d.screening_budget < 0) sc.error("budget", "the screening budget must be >= 0 simulations (0: no screening)");
    if (leaders < 1 || leaders != std::floor(leaders)) sc.error("leaders", "leaders must be a whole number >= 1");
    d.screening_leaders = static_cast<std::size_t>(leaders);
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
      t.only({"description", "signature", "adds_coordinates", "frees", "couples"});
      Mechanism m;
      m.name = p.filename().string();
      if (m.name == "control")
        throw simulate::ScenarioError(fmt::format("{}: a mechanism cannot be called 'control' (the name of each round's control fit)", file));
      m.dir = fs::absolute(p).lexically_normal().string();
      m.description = t.string("description");
      m.signature = t.string("signature");
      m.adds_coordinates = t.strings("adds_coordinates");
      if (t.has("frees")) m.frees = t.strings("frees");
      if (t.has("couples")) m.couples = t.strings("couples");
      for (const char* part : {"model.toml", "scenario.toml", "parameters.toml"})
        if (!fs::exists(p / part)) throw simulate::ScenarioError(fmt::format("{}: mechanism '{}' has no {}", file, m.name, part));
      out.push_back(m);
    }
  }
  return out;
}


}  // namespace kanegen::cli
