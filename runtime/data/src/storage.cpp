#include "kanegen/data/storage.h"

#include <cmath>
#include <set>

#include "text_fields.h"

namespace kanegen::data {

namespace {

using text::fail;

// a header count (nRows, nColumns, ...) and the line it was on; line 0 = absent
struct HeaderCount {
  std::size_t value = 0;
  std::size_t line = 0;
  std::string key;
};

struct StorageHeader {
  HeaderCount rows, columns;
  std::string in_degrees;  // "yes", "no" or "" (absent)
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// a count-valued header entry: checked to be a whole number
void note_count(HeaderCount& count, const std::string& key, const std::string& value, std::size_t line,
                const std::string& source) {
  if (!text::parse_count(value, count.value)) fail(source, line, key + " '" + value + "' is not a whole number");
  count.line = line;
  count.key = key;
}

// one header line: key=value, a version-0 "datarows N" style entry, the name line, or free text
void read_header_line(const std::string& raw, std::size_t line, bool first, const std::string& source,
                      StorageHeader& h, ChannelTable& table) {
  const std::string s = text::trim(raw);
  if (s.empty()) return;
  const auto eq = s.find('=');
  std::string key, value;
  if (eq != std::string::npos) {
    key = text::trim(s.substr(0, eq));
    value = text::trim(s.substr(eq + 1));
  } else {
    const auto words = text::split_blanks(s);
    if (words.size() == 2 && (words[0] == "datarows" || words[0] == "datacolumns")) {
      key = words[0];
      value = words[1];
    } else if (first) {
      key = "name";
      value = s;
    } else {
      return;  // free text
    }
  }
  table.metadata.emplace_back(key, value);
  if (key == "nRows" || key == "datarows") note_count(h.rows, key, value, line, source);
  if (key == "nColumns" || key == "datacolumns") note_count(h.columns, key, value, line, source);
  if (key == "inDegrees") {
    if (value != "yes" && value != "no") fail(source, line, "inDegrees is '" + value + "', expected yes or no");
    h.in_degrees = value;
  }
}

// header lines up to and including "endheader"
StorageHeader read_header(text::LineReader& lines, const std::string& source, ChannelTable& table) {
  StorageHeader h;
  std::string line;
  bool first = true;
  while (lines.next(line)) {
    if (text::trim(line) == "endheader") return h;
    read_header_line(line, lines.number(), first, source, h, table);
    first = false;
  }
  fail(source, lines.number(), "no 'endheader' line: not an OpenSim storage (.mot/.sto) file");
}

// unit of a column by the OpenSim naming conventions (see storage.h)
std::string unit_of(const std::string& name, const StorageHeader& h) {
  if (!h.in_degrees.empty()) {
    if (ends_with(name, "_tx") || ends_with(name, "_ty") || ends_with(name, "_tz")) return "m";
    return h.in_degrees == "yes" ? "deg" : "rad";
  }
  for (const char* a : {"x", "y", "z"}) {
    const std::string axis = a;
    if (ends_with(name, "_v" + axis) || ends_with(name, "_force_" + axis)) return "N";
    if (ends_with(name, "_p" + axis)) return "m";
    if (ends_with(name, "_m" + axis) || (name.find("torque") != std::string::npos && ends_with(name, "_" + axis)))
      return "N m";
  }
  return "";
}

// the label line: time first, then one channel per label
void read_labels(text::LineReader& lines, const std::string& source, const StorageHeader& h, ChannelTable& table) {
  std::string line;
  while (lines.next(line) && text::trim(line).empty()) {
  }
  if (text::trim(line).empty()) fail(source, lines.number(), "file ends before the column labels line");
  const auto labels = line.find('\t') != std::string::npos ? text::split_tabs(line) : text::split_blanks(line);
  if (labels.empty() || (labels[0] != "time" && labels[0] != "Time"))
    fail(source, lines.number(), "first column label is '" + (labels.empty() ? "" : labels[0]) + "', expected 'time'");
  if (h.columns.line && h.columns.value != labels.size())
    fail(source, lines.number(), "header says " + h.columns.key + "=" + std::to_string(h.columns.value) + " (line " +
                                     std::to_string(h.columns.line) + ") but this line has " +
                                     std::to_string(labels.size()) + " column labels");
  std::set<std::string> seen;
  for (std::size_t j = 1; j < labels.size(); ++j) {
    if (labels[j].empty()) fail(source, lines.number(), "column " + std::to_string(j + 1) + " has an empty label");
    if (!seen.insert(labels[j]).second) fail(source, lines.number(), "column label '" + labels[j] + "' repeats");
    Channel c;
    c.name = labels[j];
    c.unit = unit_of(labels[j], h);
    c.source = source + ": column " + std::to_string(j + 1) + " (" + labels[j] + ")";
    table.channels.push_back(std::move(c));
  }
}

// one row of numbers: time, then one value per channel; returns the time
double read_row(const std::string& line, std::size_t n, const std::string& source, ChannelTable& table,
                const double* previous) {
  const auto fields = text::split_blanks(line);
  const std::size_t expected = 1 + table.channels.size();
  if (fields.size() != expected)
    fail(source, n, "row has " + std::to_string(fields.size()) + " values, expected " + std::to_string(expected) +
                        " (one per column label)");
  std::vector<double> values(fields.size());
  for (std::size_t j = 0; j < fields.size(); ++j)
    if (!text::parse_number(fields[j], values[j]))
      fail(source, n, "value " + std::to_string(j + 1) + " ('" + fields[j] + "') is not a number");
  if (std::isnan(values[0])) fail(source, n, "time is nan");
  if (previous && !(values[0] > *previous)) fail(source, n, "time " + fields[0] + " does not increase");
  for (std::size_t j = 1; j < fields.size(); ++j) {
    table.channels[j - 1].t.push_back(values[0]);
    table.channels[j - 1].v.push_back(values[j]);
  }
  return values[0];
}

}  // namespace

ChannelTable parse_storage(std::istream& in, const std::string& source) {
  ChannelTable table;
  table.source = source;
  text::LineReader lines(in);
  const StorageHeader h = read_header(lines, source, table);
  read_labels(lines, source, h, table);

  std::string line;
  std::size_t rows = 0;
  double last_time = 0.0;
  std::vector<double> time;
  while (lines.next(line)) {
    if (text::trim(line).empty()) continue;
    last_time = read_row(line, lines.number(), source, table, rows ? &last_time : nullptr);
    time.push_back(last_time);
    ++rows;
  }
  if (h.rows.line && h.rows.value != rows)
    fail(source, h.rows.line, "header says " + h.rows.key + "=" + std::to_string(h.rows.value) +
                                  " but the file has " + std::to_string(rows) + " data rows (lines after the labels)");
  const double rate = text::uniform_rate_hz(time);
  for (auto& c : table.channels) c.rate_hz = rate;
  return table;
}

ChannelTable read_storage(const std::string& path) {
  auto in = text::open_text(path);
  return parse_storage(in, path);
}

}  // namespace kanegen::data
