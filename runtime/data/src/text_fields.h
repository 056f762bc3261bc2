// Line and field helpers shared by the text readers (.trc, .mot/.sto). Internal to kanegen_data.
#ifndef KANEGEN_DATA_TEXT_FIELDS_H
#define KANEGEN_DATA_TEXT_FIELDS_H

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <string>
#include <vector>

#include "kanegen/data/channel_table.h"

namespace kanegen::data::text {

[[noreturn]] inline void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw DataError(source + ":" + std::to_string(line) + ": " + what);
}

inline std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

// reads lines and counts them (1-based); a trailing CR is dropped
class LineReader {
 public:
  explicit LineReader(std::istream& in) : in_(in) {}
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::istream& in_;
  std::size_t number_ = 0;
};

// fields between tabs, each trimmed of spaces; empty fields kept ("a\t\tb" -> a, "", b)
inline std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const auto tab = line.find('\t', start);
    fields.push_back(trim(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start)));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  return fields;
}

// fields between runs of spaces or tabs; no empty fields
inline std::vector<std::string> split_blanks(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) fields.push_back(line.substr(i, j - i));
    i = j;
  }
  return fields;
}

// a decimal number, or "nan" (any case, optional sign) for a missing value; false for anything
// else, infinities included
inline bool parse_number(const std::string& field, double& value) {
  if (field.empty()) return false;
  const char* begin = field.c_str();
  char* end = nullptr;
  const double x = std::strtod(begin, &end);
  if (end != begin + field.size()) return false;
  if (std::isnan(x)) {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (!std::isfinite(x)) return false;
  // strtod also takes hexadecimal; recordings never hold it
  if (field.find_first_of("xX") != std::string::npos) return false;
  value = x;
  return true;
}

// a non-negative integer (digits only)
inline bool parse_count(const std::string& field, std::size_t& value) {
  if (field.empty() || field.size() > 15) return false;
  std::size_t v = 0;
  for (char c : field) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  value = v;
  return true;
}

// 1/dt when the times step uniformly (every step within 1 % of the mean step), else 0
inline double uniform_rate_hz(const std::vector<double>& t) {
  if (t.size() < 2) return 0.0;
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(dt > 0.0)) return 0.0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::fabs((t[i] - t[i - 1]) - dt) > 0.01 * dt) return 0.0;
  return 1.0 / dt;
}

inline std::ifstream open_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": cannot open the file");
  return in;
}

}  // namespace kanegen::data::text

#endif
