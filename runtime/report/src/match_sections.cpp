#include "kanegen/report/match_sections.h"

#include <filesystem>

#include "kanegen/report/csv_columns.h"
#include "kanegen/report/json_file.h"
#include "kanegen/report/simulation_sections.h"

namespace kanegen::report {
namespace {

Json trials_table(const Json& score) {
  Json rows = Json::array();
  for (const auto& [name, t] : score["trials"].items())
    rows.push_back({name, cell(t, "fitted"), cell(t, "total"), cell(t, "match"),
                    cell(t, "penalty"), cell(t, "failed")});
  return table_item("Trials", {"trial", "fitted", "total", "match", "penalty", "failed"}, rows);
}

Json counts_table(const Json& score) {
  Json rows = Json::array();
  for (const char* k : {"fitted_mean", "simulations", "rounds", "failed_simulations"})
    if (score.contains(k)) rows.push_back({k, cell(score, k)});
  return table_item("Match", {"key", "value"}, rows);
}

Json penalty_table(const Json& penalties) {
  Json rows = Json::array();
  for (const auto& [name, p] : penalties.items())
    rows.push_back({name, cell(p, "kind"), cell(p, "measured"), p.contains("range") ? cell(p, "range") : cell(p, "limit"),
                    cell(p, "value")});
  return table_item("Penalties: measured against their limits", {"penalty", "kind", "measured", "limit", "adds"}, rows);
}

// a trial's breakdown: the component tree and the penalties, or its error
Json breakdown_items(const Json& s) {
  Json items = Json::array();
  if (s.contains("error")) items.push_back(text_item("failed: " + s["error"].get<std::string>()));
  if (s.contains("components")) {
    Json rows = Json::array();
    for (const auto& [name, c] : s["components"].items()) add_component_rows(name, c, 0, rows);
    items.push_back(table_item("Components", {"component", "kind", "value"}, rows));
  }
  if (s.contains("penalties") && !s["penalties"].empty()) items.push_back(penalty_table(s["penalties"]));
  return items;
}

Json convergence_plot(const CsvColumns& c) {
  const std::vector<double>* sims = c.find("simulations");
  const std::vector<double>* best = c.find("best_score");
  if (!sims || !best) return nullptr;
  return plot_item("Convergence", "best score", "simulations", *sims, {{"best score", *best}}, {}, true);
}

Json values_table(const Json& score) {
  Json rows = Json::array();
  for (const auto& [trial, t] : score["trials"].items())
    if (t.contains("values"))
      for (const auto& [name, v] : t["values"].items()) rows.push_back({trial, name, cell(t["values"], name)});
  return table_item("Fitted values", {"trial", "number", "value"}, rows);
}

// the recording named for the trial (first: the first trial, which "" also names), "" for none
std::string recording_of(const std::map<std::string, std::string>& recordings, const std::string& trial, bool first) {
  auto it = recordings.find(trial);
  if (it == recordings.end() && first) it = recordings.find("");
  return it == recordings.end() ? "" : it->second;
}

void check_recording_names(const std::map<std::string, std::string>& recordings, const Json& trials,
                           const std::string& dir) {
  for (const auto& [name, rec] : recordings) {
    if (name.empty() || trials.contains(name)) continue;
    std::string names;
    for (const auto& [trial, t] : trials.items()) names += (names.empty() ? "" : ", ") + trial;
    throw std::runtime_error("--recording " + name + ": " + dir + " has no trial " + name + " (trials: " + names + ")");
  }
}

}  // namespace

void add_component_rows(const std::string& name, const Json& c, int depth, Json& rows) {
  rows.push_back({std::string(2 * depth, ' ') + name, cell(c, "kind"), cell(c, "value")});
  if (c.contains("of") && c["of"].is_object())
    for (const auto& [child, cc] : c["of"].items()) add_component_rows(child, cc, depth + 1, rows);
}

std::vector<Json> match_sections(const std::string& dir, const std::string& id, const std::string& title,
                                 const std::map<std::string, std::string>& recordings) {
  const Json score = read_json_file(dir + "/score.json");
  check_recording_names(recordings, score["trials"], dir);
  std::vector<Json> out;
  Json overview = Json::array({counts_table(score), trials_table(score)});
  const Json conv = convergence_plot(read_csv_columns(dir + "/convergence.csv"));
  if (!conv.is_null()) overview.push_back(conv);
  out.push_back(section(id + "score", title + "Score and convergence", overview));
  for (const auto& [trial, t] : score["trials"].items()) {
    const std::string tdir = dir + "/" + trial;
    if (std::filesystem::exists(tdir + "/score.json"))
      out.push_back(section(id + trial + "-breakdown", title + trial + ": score breakdown",
                            breakdown_items(read_json_file(tdir + "/score.json"))));
  }
  out.push_back(section(id + "values", title + "Fitted values", Json::array({values_table(score)})));
  bool first = true;
  for (const auto& [trial, t] : score["trials"].items()) {
    const std::string tdir = dir + "/" + trial, rec = recording_of(recordings, trial, first);
    first = false;
    if (!std::filesystem::exists(tdir + "/timeseries.csv")) continue;
    SimulationFolder f = read_simulation_folder(tdir);
    if (!rec.empty()) add_recording(f, rec);
    for (Json& s : simulation_sections(f, id + trial + "-", title + trial + ": "))
      out.push_back(std::move(s));
  }
  return out;
}

}  // namespace kanegen::report
