#include "kanegen/report/diagnosis_sections.h"

#include <algorithm>
#include <filesystem>

#include "kanegen/report/channels.h"
#include "kanegen/report/csv_columns.h"
#include "kanegen/report/json_file.h"
#include "kanegen/report/simulation_sections.h"
#include "kanegen/report/stick_figure.h"

namespace kanegen::report {
namespace {

std::size_t index_in(std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  names.push_back(n);
  return names.size() - 1;
}

// a round's candidates, the largest held-out improvement first
Json ranking_table(const Json& round) {
  std::vector<Json> cs(round["candidates"].begin(), round["candidates"].end());
  std::stable_sort(cs.begin(), cs.end(), [](const Json& a, const Json& b) {
    return number_at(a, "held_out_improvement") > number_at(b, "held_out_improvement");
  });
  const std::string accepted = round.contains("accepted") && round["accepted"].is_string() ? round["accepted"].get<std::string>() : "";
  Json rows = Json::array();
  for (const Json& c : cs)
    rows.push_back({c.value("mechanism", ""), cell(c, "new_numbers"), cell(c, "fit"), cell(c, "fit_improvement"),
                    cell(c, "fit_needed"), cell(c, "held_out_mean"), cell(c, "held_out_improvement"),
                    cell(c, "held_out_needed"), cell(c, "passed"), c.value("mechanism", "") == accepted ? "accepted" : "",
                    cell(c, "signature")});
  const Json& control = round["control"];
  rows.push_back({"(control)", 0, cell(control, "fit"), "", "", cell(control, "held_out_mean"), "", "", "", "", ""});
  return table_item("Round " + round.value("round", Json("?")).dump() + ": candidates ranked",
                    {"mechanism", "new numbers", "fit", "fit gain", "needed", "held-out mean", "held-out gain",
                     "needed", "passed", "", "signature"},
                    rows);
}

Json rule_table(const Json& rule) {
  Json rows = Json::array();
  for (const auto& [k, v] : rule.items()) rows.push_back({k, v.is_string() ? v.get<std::string>() : v.dump()});
  return table_item("The rule", {"", ""}, rows);
}

// a trial's compared channels before (the base fit) and after the diagnosis, on the base fit's
// time, recorded once
Json before_after_plots(const std::string& before_dir, const std::string& after_dir, const std::string& trial) {
  Json items = Json::array();
  const std::string b = before_dir + "/" + trial + "/comparison.csv", a = after_dir + "/" + trial + "/comparison.csv";
  if (!std::filesystem::exists(b) || !std::filesystem::exists(a)) return items;
  const CsvColumns before = read_csv_columns(b), after = read_csv_columns(a);
  for (const std::string& ch : compared_channels(before)) {
    const std::vector<double>* aft = after.find(ch + "_simulated");
    if (!aft) continue;
    const Shown sh = shown(ch);
    items.push_back(plot_item(ch, sh.unit.empty() ? ch : sh.unit, "time (s)", before.columns[0],
                              {{"before", scaled(*before.find(ch + "_simulated"), sh)},
                               {"after", scaled(interpolated(after.columns[0], *aft, before.columns[0]), sh)},
                               {"recorded", scaled(*before.find(ch + "_recorded"), sh)}},
                              {}));
  }
  return items;
}

// the base fit's folder: base/seed_S of the seed with the best score
std::string base_fit_dir(const std::string& dir, const Json& d) {
  const Json seeds = d["rule"].value("seeds", Json::array()), scores = d["base"].value("seeds", Json::array());
  std::size_t best = 0;
  for (std::size_t i = 1; i < std::min(seeds.size(), scores.size()); ++i)
    if (scores[i].get<double>() < scores[best].get<double>()) best = i;
  return dir + "/base/seed_" + (seeds.empty() ? std::string("1") : seeds[best].dump());
}

// the fitted trials (in where, not held out) and the held-out ones, each before and after
void add_before_after(const std::string& dir, const Json& d, std::vector<Json>& out) {
  if (!d.contains("after") || !d["after"].contains("fit_files")) return;
  const std::string after_fit = d["after"]["fit_files"].get<std::string>();
  const std::string after_root = std::filesystem::path(after_fit).parent_path().string();
  const Json held_out = d["base"].value("held_out", Json::object());
  const Json trials = d["where"].value("trials", Json::object());
  for (const auto& [trial, w] : trials.items()) {
    const bool fitted = !held_out.contains(trial);
    const std::string before = fitted ? base_fit_dir(dir, d) : dir + "/base/held_out_" + trial + "/fit";
    const std::string after = fitted ? after_fit : after_root + "/held_out_" + trial + "/fit";
    const Json items = before_after_plots(before, after, trial);
    if (!items.empty())
      out.push_back(section("before-after-" + trial, std::string(fitted ? "Fitted" : "Held-out") + " trial " + trial +
                                                         ": before and after", items));
  }
}

}  // namespace

Json where_heatmap(const std::string& trial, const Json& t) {
  std::vector<std::string> channels, phases;
  if (t.contains("phases"))
    for (const Json& p : t["phases"]) index_in(phases, p.value("name", ""));
  std::vector<std::vector<double>> sum;
  if (t.contains("cells"))
    for (const Json& c : t["cells"]) {
      const std::size_t r = index_in(channels, c.value("channel", "")), k = index_in(phases, c.value("phase", ""));
      if (sum.size() < channels.size()) sum.resize(channels.size());
      for (auto& row : sum) row.resize(phases.size(), -1);
      const double share = number_at(c, "score_share");
      sum[r][k] = (sum[r][k] < 0 ? 0 : sum[r][k]) + (share == share ? share : 0);
    }
  Json values = Json::array();
  for (const auto& row : sum) {
    Json r = Json::array();
    for (double v : row) r.push_back(v < 0 ? Json(nullptr) : rounded(v));
    values.push_back(r);
  }
  return heatmap_item(trial + ": share of the score by channel and phase", channels, phases, values, "score share");
}

std::vector<Json> diagnosis_sections(const std::string& dir) {
  const Json d = read_json_file(dir + "/diagnosis.json");
  std::vector<Json> out;
  Json intro = Json::array({text_item(d.value("summary", ""))});
  if (d.contains("rule")) intro.push_back(rule_table(d["rule"]));
  out.push_back(section("summary", "Summary", intro));
  Json where = Json::array();
  if (d.contains("where") && d["where"].contains("trials"))
    for (const auto& [trial, t] : d["where"]["trials"].items()) {
      Json h = where_heatmap(trial, t);
      if (!h["rows"].empty()) where.push_back(std::move(h));
    }
  if (!where.empty()) out.push_back(section("where", "Where the base fit differs", where));
  Json ranked = Json::array();
  if (d.contains("rounds"))
    for (const Json& r : d["rounds"]) ranked.push_back(ranking_table(r));
  if (!ranked.empty()) out.push_back(section("candidates", "Candidates", ranked));
  add_before_after(dir, d, out);
  return out;
}

}  // namespace kanegen::report
