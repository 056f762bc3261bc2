#include "kanegen/data/trc.h"

#include <cmath>
#include <limits>
#include <set>

#include "text_fields.h"

namespace kanegen::data {

namespace {

using text::fail;

// fields of one line: tab separated when it has a tab, otherwise blank separated
std::vector<std::string> fields_of(const std::string& line) {
  return line.find('\t') != std::string::npos ? text::split_tabs(line) : text::split_blanks(line);
}

struct TrcHeader {
  double rate_hz = 0.0;
  std::size_t frames = 0;
  std::size_t markers = 0;
  std::string units;
  std::size_t keys_line = 0;    // line of the key names (2)
  std::size_t values_line = 0;  // line of the values (3)
};

// next line or a "file:line: ..." error naming what was expected there
std::string expect_line(text::LineReader& lines, const std::string& source, const std::string& what) {
  std::string line;
  if (!lines.next(line)) fail(source, lines.number() + 1, "file ends where " + what + " was expected");
  return line;
}

// lines 1-3: file type, then the keys and their values
TrcHeader read_header(text::LineReader& lines, const std::string& source, ChannelTable& table) {
  const std::string first = expect_line(lines, source, "the 'PathFileType' line");
  if (text::trim(first).rfind("PathFileType", 0) != 0)
    fail(source, 1, "not a TRC file: line 1 should start with 'PathFileType'");
  TrcHeader h;
  const auto keys = fields_of(expect_line(lines, source, "the header keys (DataRate, ...)"));
  h.keys_line = lines.number();
  const auto values = fields_of(expect_line(lines, source, "the header values"));
  h.values_line = lines.number();
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (!keys[i].empty()) table.metadata.emplace_back(keys[i], i < values.size() ? values[i] : "");

  // the four keys the data need
  const auto value_of = [&](const std::string& key) -> std::string {
    const std::string* v = table.meta(key);
    if (!v) fail(source, h.keys_line, "header has no '" + key + "'");
    return *v;
  };
  if (!text::parse_number(value_of("DataRate"), h.rate_hz) || !(h.rate_hz > 0.0))
    fail(source, h.values_line, "DataRate '" + value_of("DataRate") + "' is not a positive number");
  if (!text::parse_count(value_of("NumFrames"), h.frames))
    fail(source, h.values_line, "NumFrames '" + value_of("NumFrames") + "' is not a whole number");
  if (!text::parse_count(value_of("NumMarkers"), h.markers))
    fail(source, h.values_line, "NumMarkers '" + value_of("NumMarkers") + "' is not a whole number");
  h.units = value_of("Units");
  if (h.units.empty()) fail(source, h.values_line, "Units is empty");
  return h;
}

// line 4: "Frame#", "Time", then one name per marker (each followed by two empty fields)
std::vector<std::string> read_names(text::LineReader& lines, const std::string& source, const TrcHeader& h) {
  const auto fields = fields_of(expect_line(lines, source, "the marker names line (Frame# Time ...)"));
  if (fields.size() < 2 || fields[0].rfind("Frame", 0) != 0 || fields[1] != "Time")
    fail(source, lines.number(), "marker names line should start with 'Frame#' and 'Time'");
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (std::size_t i = 2; i < fields.size(); ++i) {
    if (fields[i].empty()) continue;
    if (!seen.insert(fields[i]).second) fail(source, lines.number(), "marker '" + fields[i] + "' named twice");
    names.push_back(fields[i]);
  }
  if (names.size() != h.markers)
    fail(source, lines.number(), "NumMarkers is " + std::to_string(h.markers) + " (line " +
                                     std::to_string(h.values_line) + ") but this line names " +
                                     std::to_string(names.size()) + " markers");
  return names;
}

// one channel per marker coordinate, empty until the rows are read
void add_channels(ChannelTable& table, const std::vector<std::string>& names, const TrcHeader& h) {
  static const char* axis[3] = {"x", "y", "z"};
  static const char* axis_upper[3] = {"X", "Y", "Z"};
  for (std::size_t m = 0; m < names.size(); ++m)
    for (int k = 0; k < 3; ++k) {
      Channel c;
      c.name = names[m] + "." + axis[k];
      c.unit = h.units;
      c.rate_hz = h.rate_hz;
      c.source = table.source + ": column " + std::to_string(3 + 3 * m + k) + " (" + names[m] + " " + axis_upper[k] + ")";
      table.channels.push_back(std::move(c));
    }
}

// whether a line holds data rather than the X1 Y1 Z1 axis labels: its first field is a number
bool is_data_line(const std::string& line) {
  const auto fields = fields_of(line);
  double x = 0.0;
  return !fields.empty() && text::parse_number(fields[0], x);
}

// one data row: frame number (not used), time, then x y z per marker; returns the time, which
// must be after `previous` (when there is one)
double read_row(const std::string& line, std::size_t line_number, const std::string& source, ChannelTable& table,
                const double* previous) {
  const auto fields = fields_of(line);
  const std::size_t nvalues = table.channels.size();
  if (fields.size() > 2 + nvalues) {
    // trailing empty fields are harmless, others mean a marker too many
    for (std::size_t i = 2 + nvalues; i < fields.size(); ++i)
      if (!fields[i].empty())
        fail(source, line_number, "row has " + std::to_string(fields.size()) + " fields, more than the " +
                                      std::to_string(2 + nvalues) + " of Frame#, Time and x y z per marker");
  }
  double t = 0.0;
  if (fields.size() < 2 || !text::parse_number(fields[1], t) || std::isnan(t))
    fail(source, line_number, "Time (field 2) is missing or not a number");
  if (previous && !(t > *previous)) fail(source, line_number, "Time " + fields[1] + " does not increase");
  for (std::size_t j = 0; j < nvalues; ++j) {
    double v = std::numeric_limits<double>::quiet_NaN();
    const std::size_t f = 2 + j;
    if (f < fields.size() && !fields[f].empty() && !text::parse_number(fields[f], v))
      fail(source, line_number, "field " + std::to_string(f + 1) + " ('" + fields[f] + "') is not a number");
    table.channels[j].t.push_back(t);
    table.channels[j].v.push_back(v);
  }
  return t;
}

}  // namespace

ChannelTable parse_trc(std::istream& in, const std::string& source) {
  ChannelTable table;
  table.source = source;
  text::LineReader lines(in);
  const TrcHeader h = read_header(lines, source, table);
  const auto names = read_names(lines, source, h);
  add_channels(table, names, h);

  // rows: the axis-label line (if present) and blank lines are skipped
  std::string line;
  std::size_t rows = 0;
  double last_time = 0.0;
  bool first = true;
  while (lines.next(line)) {
    if (text::trim(line).empty()) continue;
    if (first && !is_data_line(line)) {
      first = false;
      continue;
    }
    first = false;
    last_time = read_row(line, lines.number(), source, table, rows ? &last_time : nullptr);
    ++rows;
  }
  if (rows != h.frames)
    fail(source, h.values_line, "NumFrames is " + std::to_string(h.frames) + " but the file has " +
                                    std::to_string(rows) + " data rows");
  return table;
}

ChannelTable read_trc(const std::string& path) {
  auto in = text::open_text(path);
  return parse_trc(in, path);
}

}  // namespace kanegen::data
