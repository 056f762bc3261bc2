#include "kanegen/report/simulation_sections.h"

#include <cmath>
#include <filesystem>

#include "kanegen/data/recording_io.h"
#include "kanegen/report/channels.h"
#include "kanegen/report/json_file.h"
#include "kanegen/report/recorded_figure.h"
#include "kanegen/report/stick_figure.h"

namespace kanegen::report {
namespace {

const char* const simulated_suffix = "_simulated";
const char* const recorded_suffix = "_recorded";
// a stick figure's frames at most: smooth at a tenth of real time for a second of movement
const std::size_t stick_frames = 300;

std::string stem(const std::string& s, const std::string& suffix) { return s.substr(0, s.size() - suffix.size()); }

// the unit (the plot's title names the column), else the name
std::string axis_label(const std::string& name, const Shown& s) { return s.unit.empty() ? name : s.unit; }

Json compared_plot(const CsvColumns& c, const std::string& channel, const std::vector<Event>& events) {
  const Shown s = shown(channel);
  return plot_item(channel, axis_label(channel, s), "time (s)", c.columns[0],
                   {{"simulated", scaled(*c.find(channel + simulated_suffix), s)},
                    {"recorded", scaled(*c.find(channel + recorded_suffix), s)}},
                   events);
}

// the columns of a group, each alone or all in one plot
Json group_plots(const CsvColumns& ts, Group g, bool together, const std::vector<Event>& events) {
  Json items = Json::array();
  std::vector<Series> all;
  std::string unit;
  for (std::size_t i = 1; i < ts.names.size(); ++i) {
    const std::string& n = ts.names[i];
    if (group_of(n) != g) continue;
    const Shown s = shown(n);
    if (together) {
      all.push_back({n, scaled(ts.columns[i], s)});
      unit = s.unit;
    } else {
      items.push_back(plot_item(n, axis_label(n, s), "time (s)", ts.columns[0], {{"simulated", scaled(ts.columns[i], s)}}, events));
    }
  }
  if (together && !all.empty())
    items.push_back(plot_item(group_title(g), unit, "time (s)", ts.columns[0], all, events));
  return items;
}

// per column of the group: its largest |value| and when
Json peak_table(const CsvColumns& ts, Group g) {
  Json rows = Json::array();
  for (std::size_t i = 1; i < ts.names.size(); ++i) {
    if (group_of(ts.names[i]) != g) continue;
    const std::vector<double>& v = ts.columns[i];
    std::size_t at = 0;
    for (std::size_t k = 1; k < v.size(); ++k)
      if (std::fabs(v[k]) > std::fabs(v[at])) at = k;
    const Shown s = shown(ts.names[i]);
    if (v.empty()) continue;
    rows.push_back({ts.names[i], rounded(s.scale * std::fabs(v[at])), s.unit, rounded(ts.columns[0][at])});
  }
  return table_item("Peaks", {"column", "largest |value|", "unit", "at t (s)"}, rows);
}

// the summary's numbers, objects one level deep as key.name
Json summary_table(const Json& summary) {
  Json rows = Json::array();
  for (const auto& [k, v] : summary.items()) {
    if (v.is_object()) {
      for (const auto& [k2, v2] : v.items())
        if (v2.is_number()) rows.push_back({k + "." + k2, rounded(v2.get<double>())});
    } else if (v.is_number()) {
      rows.push_back({k, rounded(v.get<double>())});
    } else if (v.is_boolean() || v.is_null()) {
      rows.push_back({k, v.is_null() ? Json("-") : Json(v.get<bool>() ? "true" : "false")});
    } else if (v.is_array()) {
      Json a = Json::array();
      for (const Json& e : v) a.push_back(e.is_number() ? rounded(e.get<double>()) : e);
      rows.push_back({k, a.dump()});
    }
  }
  return table_item("summary.json", {"key", "value"}, rows);
}

std::string group_id(Group g) {
  static const char* const ids[] = {"grf", "angles", "trunk", "com", "torques", "deformations", "accelerations", "energy", "other"};
  return ids[static_cast<int>(g)];
}

// the movement's groups: recorded beside simulated where the comparison has the group, else the
// simulation alone
void add_movement_groups(const SimulationFolder& f, const std::vector<Event>& ev, const std::string& id,
                         const std::string& title, std::vector<Json>& out) {
  const std::vector<std::string> compared = f.comparison ? compared_channels(*f.comparison) : std::vector<std::string>{};
  for (Group g : {Group::grf, Group::joint_angles, Group::trunk, Group::com, Group::other}) {
    Json items = Json::array();
    for (const std::string& c : compared)
      if (group_of(c) == g) items.push_back(compared_plot(*f.comparison, c, ev));
    if (items.empty() && g != Group::other) items = group_plots(f.timeseries, g, false, ev);
    if (items.empty()) continue;
    const std::string what = items[0]["series"].size() == 2 ? ": recording and simulation" : "";
    out.push_back(section(id + group_id(g), title + group_title(g) + what, items));
  }
}

// the stick figure of the simulation and, where f has one, of its recording (null when neither has
// points); the recording's events join ev. A simulation's first row is its t = 0.
Json stick_figure(const SimulationFolder& f, std::vector<Event>& ev) {
  const CsvColumns& ts = f.timeseries;
  const std::vector<std::size_t> frames = frame_rows(ts.rows(), stick_frames);
  const std::vector<double> t = at_rows(ts.columns[0], frames);
  const std::vector<StickPoint> points = stick_points(ts, frames);
  std::vector<StickPoint> recorded;
  if (f.recording) {
    const RecordedFigure r = recorded_figure(*f.recording, f.recording_dir, t, stick_points(ts, {0}));
    for (const Event& e : recorded_events(*f.recording, r.time_shift_s)) ev.push_back(e);
    recorded = r.points;
  }
  if (points.empty() && recorded.empty()) return nullptr;
  return stick_item(f.recording ? "simulation (lines) and recording (dots, dashed)" : "simulation", t, points, recorded);
}

}  // namespace

void add_recording(SimulationFolder& f, const std::string& rec_dir) {
  f.recording = data::read_recording(rec_dir);
  f.recording_dir = rec_dir;
}

std::vector<std::string> compared_channels(const CsvColumns& c) {
  std::vector<std::string> names;
  for (const std::string& n : c.names)
    if (ends_with(n, simulated_suffix) && c.find(stem(n, simulated_suffix) + recorded_suffix))
      names.push_back(stem(n, simulated_suffix));
  return names;
}

SimulationFolder read_simulation_folder(const std::string& dir) {
  SimulationFolder f;
  f.dir = dir;
  f.timeseries = read_csv_columns(dir + "/timeseries.csv");
  if (std::filesystem::exists(dir + "/summary.json")) f.summary = read_json_file(dir + "/summary.json");
  if (std::filesystem::exists(dir + "/comparison.csv")) f.comparison = read_csv_columns(dir + "/comparison.csv");
  return f;
}

std::vector<Event> simulation_events(const Json& summary) {
  std::vector<Event> ev;
  const double td = number_at(summary, "first_touchdown_s"), to = number_at(summary, "takeoff_s");
  if (std::isfinite(td)) ev.push_back({td, "touchdown"});
  if (std::isfinite(to)) ev.push_back({to, "take-off"});
  return ev;
}

std::vector<Json> simulation_sections(const SimulationFolder& f, const std::string& id, const std::string& title) {
  std::vector<Json> out;
  std::vector<Event> ev = simulation_events(f.summary);
  const Json stick = f.timeseries.rows() ? stick_figure(f, ev) : Json(nullptr);
  if (f.summary.is_object()) out.push_back(section(id + "summary", title + "Summary", Json::array({summary_table(f.summary)})));
  add_movement_groups(f, ev, id, title, out);
  for (Group g : {Group::torques, Group::deformations, Group::accelerations, Group::energy}) {
    Json items = group_plots(f.timeseries, g, true, ev);
    if (items.empty()) continue;
    if (g == Group::deformations || g == Group::accelerations) items.push_back(peak_table(f.timeseries, g));
    out.push_back(section(id + group_id(g), title + group_title(g), items));
  }
  if (!stick.is_null()) out.push_back(section(id + "stick", title + "Stick figure", Json::array({stick})));
  return out;
}

}  // namespace kanegen::report
