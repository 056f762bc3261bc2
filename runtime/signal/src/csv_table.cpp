#include "kanegen/signal/csv_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kanegen::signal {

namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::stringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return j;
  std::string there;
  for (const auto& n : names) there += (there.empty() ? "" : ", ") + n;
  throw std::runtime_error(source + ": no column '" + name + "' (columns: " + there + ")");
}

CsvTable parse_csv_table(std::istream& in, const std::string& source) {
  CsvTable table;
  table.source = source;
  std::string line;
  std::size_t line_number = 0;
  std::size_t header_line = 0;

  // header: first non-empty line, `time` first, names unique and non-empty
  while (std::getline(in, line)) {
    ++line_number;
    if (!trim(line).empty()) break;
  }
  if (trim(line).empty()) fail(source, line_number, "empty file: expected a header row starting with 'time'");
  header_line = line_number;
  for (std::string name : split_fields(line)) {
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
    if (name.empty()) fail(source, header_line, "empty column name in the header");
    for (const auto& seen : table.names)
      if (seen == name) fail(source, header_line, "column '" + name + "' appears twice in the header");
    table.names.push_back(name);
  }
  if (table.names.front() != "time")
    fail(source, header_line, "first column must be 'time' (s), is '" + table.names.front() + "'");
  if (table.names.size() < 2) fail(source, header_line, "no signal columns after 'time'");
  table.columns.resize(table.names.size());

  // rows of finite numbers, as many as header names
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() != table.names.size())
      fail(source, line_number, "expected " + std::to_string(table.names.size()) +
                                    " fields as in the header, found " + std::to_string(fields.size()));
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const char* text = fields[j].c_str();
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(text, &end);
      if (fields[j].empty() || end == text || *end != '\0')
        fail(source, line_number, "column '" + table.names[j] + "': cannot read '" + fields[j] + "' as a number");
      if (!std::isfinite(value) || errno == ERANGE)
        fail(source, line_number, "column '" + table.names[j] + "': value '" + fields[j] + "' is not a finite number");
      table.columns[j].push_back(value);
    }
    table.row_line.push_back(line_number);
  }
  if (table.rows() < 2)
    fail(source, line_number, "needs at least 2 data rows, has " + std::to_string(table.rows()));
  return table;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  return parse_csv_table(in, path);
}

double uniform_sampling_rate_hz(const CsvTable& table) {
  const std::vector<double>& t = table.columns.at(0);
  const std::size_t n = t.size();
  for (std::size_t i = 1; i < n; ++i)
    if (!(t[i] > t[i - 1])) {
      std::ostringstream msg;
      msg << "time " << t[i] << " does not increase";
      fail(table.source, table.row_line[i], msg.str());
    }
  // the step is the median interval, so that a missing or extra row is found at its own line
  std::vector<double> steps(n - 1);
  for (std::size_t i = 1; i < n; ++i) steps[i - 1] = t[i] - t[i - 1];
  std::nth_element(steps.begin(), steps.begin() + (n - 1) / 2, steps.end());
  const double dt = steps[(n - 1) / 2];
  for (std::size_t i = 1; i < n; ++i) {
    const bool step_off = std::abs(t[i] - t[i - 1] - dt) > 0.01 * dt;
    const bool drifted = std::abs(t[i] - (t[0] + double(i) * dt)) > 0.01 * dt;
    if (step_off || drifted) {
      std::ostringstream msg;
      msg << "time " << t[i] << " s is off the uniform step " << dt << " s of the file";
      if (step_off) msg << " (" << (t[i] - t[i - 1]) / dt << " steps after the row before: a row missing or extra?)";
      msg << "; resample to a constant rate first";
      fail(table.source, table.row_line[i], msg.str());
    }
  }
  return 1.0 / dt;
}

std::size_t first_row_at_or_after(const CsvTable& table, double time_s) {
  const std::vector<double>& t = table.columns.at(0);
  const double tolerance = 0.01 * (t.back() - t.front()) / double(t.size() - 1);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= time_s - tolerance) return i;
  std::ostringstream msg;
  msg << table.source << ": time " << time_s << " s is after the last row (" << t.back() << " s)";
  throw std::runtime_error(msg.str());
}

}  // namespace kanegen::signal
