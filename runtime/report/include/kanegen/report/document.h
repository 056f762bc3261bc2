// kanegen report: a report as data. A document is {"title", "kind", "folder", "sections": [...]};
// a section is {"id", "title", "items": [...]}; each item is drawn by the page's script by its
// "type": plot, table, heatmap, stick or text. Numbers are kept to 6 significant digits (what a
// screen shows; it keeps the page small), non-finite ones as null (a gap in a plot).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace kanegen::report {

using Json = nlohmann::ordered_json;

struct Series {
  std::string label;
  std::vector<double> y;  // (the plot's x)
};

struct Event {
  double t = 0;  // (s)
  std::string label;
  bool recorded = false;  // a recording's event, drawn apart from the simulation's
};

// values (n) rounded to 6 significant digits, non-finite as null
Json rounded(const std::vector<double>& values);
Json rounded(double value);

// a line plot of series over x (n each); events are vertical marks at their times
Json plot_item(const std::string& title, const std::string& y_label, const std::string& x_label,
               const std::vector<double>& x, const std::vector<Series>& series, const std::vector<Event>& events,
               bool log_y = false);

// object[key] as a table cell: a number rounded, a boolean "yes"/"no", text as it is, "-" where
// missing or null, anything else as JSON text
Json cell(const Json& object, const std::string& key);

// a table: columns (m) names, rows each m cells (text, numbers or null)
Json table_item(const std::string& title, const std::vector<std::string>& columns, const Json& rows);

// a heat map: values (rows x columns, null where there is no cell), coloured from 0 to its largest
Json heatmap_item(const std::string& title, const std::vector<std::string>& rows,
                  const std::vector<std::string>& columns, const Json& values, const std::string& unit);

struct StickPoint {
  std::string chain, name;  // a figure joins each chain's points in order
  std::vector<double> x, y;  // (the stick figure's t) horizontal and vertical position (m)
};

// a stick figure: each chain's points joined in order, animated over t (n); recorded points drawn
// as dots, those of one chain (not "") joined by dashed lines; positions to 0.1 mm
Json stick_item(const std::string& title, const std::vector<double>& t, const std::vector<StickPoint>& simulated,
                const std::vector<StickPoint>& recorded);

Json text_item(const std::string& text);

Json section(const std::string& id, const std::string& title, const Json& items);

}  // namespace kanegen::report
