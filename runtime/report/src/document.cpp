#include "kanegen/report/document.h"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace kanegen::report {

Json rounded(double value) {
  if (!std::isfinite(value)) return nullptr;
  return std::strtod(fmt::format("{:.6g}", value).c_str(), nullptr);
}

Json rounded(const std::vector<double>& values) {
  Json a = Json::array();
  for (double v : values) a.push_back(rounded(v));
  return a;
}

Json cell(const Json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return "-";
  const Json& v = j[key];
  if (v.is_number()) return rounded(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return v;
  return v.dump();
}

Json plot_item(const std::string& title, const std::string& y_label, const std::string& x_label,
               const std::vector<double>& x, const std::vector<Series>& series, const std::vector<Event>& events,
               bool log_y) {
  Json s = Json::array();
  for (const Series& one : series) s.push_back({{"label", one.label}, {"y", rounded(one.y)}});
  Json e = Json::array();
  for (const Event& one : events) {
    e.push_back({{"t", rounded(one.t)}, {"label", one.label}});
    if (one.recorded) e.back()["recorded"] = true;
  }
  return {{"type", "plot"}, {"title", title}, {"y_label", y_label}, {"x_label", x_label}, {"log_y", log_y},
          {"x", rounded(x)}, {"series", s}, {"events", e}};
}

Json table_item(const std::string& title, const std::vector<std::string>& columns, const Json& rows) {
  return {{"type", "table"}, {"title", title}, {"columns", columns}, {"rows", rows}};
}

Json heatmap_item(const std::string& title, const std::vector<std::string>& rows,
                  const std::vector<std::string>& columns, const Json& values, const std::string& unit) {
  return {{"type", "heatmap"}, {"title", title}, {"rows", rows}, {"columns", columns}, {"values", values},
          {"unit", unit}};
}

namespace {

// positions to 0.1 mm
Json millimetre_tenths(const std::vector<double>& metres) {
  Json a = Json::array();
  for (double v : metres) a.push_back(std::isfinite(v) ? Json(std::round(v * 1e4) / 1e4) : Json(nullptr));
  return a;
}

Json points(const std::vector<StickPoint>& ps) {
  Json a = Json::array();
  for (const StickPoint& p : ps)
    a.push_back({{"chain", p.chain}, {"name", p.name}, {"x", millimetre_tenths(p.x)}, {"y", millimetre_tenths(p.y)}});
  return a;
}

}  // namespace

Json stick_item(const std::string& title, const std::vector<double>& t, const std::vector<StickPoint>& simulated,
                const std::vector<StickPoint>& recorded) {
  return {{"type", "stick"}, {"title", title}, {"t", rounded(t)}, {"simulated", points(simulated)},
          {"recorded", points(recorded)}};
}

Json text_item(const std::string& text) { return {{"type", "text"}, {"text", text}}; }

Json section(const std::string& id, const std::string& title, const Json& items) {
  return {{"id", id}, {"title", title}, {"items", items}};
}

}  // namespace kanegen::report
