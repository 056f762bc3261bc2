#include "kanegen/report/csv_columns.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace kanegen::report {
namespace {

struct Field {
  std::string text;
  std::size_t col;  // 1-based column of its first character
};

std::vector<Field> split(const std::string& line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    std::size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '"')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '"' || line[b - 1] == '\r')) --b;
    fields.push_back({line.substr(a, b - a), a + 1});
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

[[noreturn]] void fail(const std::string& source, std::size_t line, std::size_t col, const std::string& what) {
  throw std::runtime_error(fmt::format("{}:{}:{}: {}", source, line, col, what));
}

double number(const Field& f, const std::string& source, std::size_t line) {
  const char* begin = f.text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (f.text.empty() || end != begin + f.text.size())
    fail(source, line, f.col, fmt::format("'{}' is not a number", f.text));
  return v;
}

}  // namespace

const std::vector<double>* CsvColumns::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return &columns[i];
  return nullptr;
}

CsvColumns parse_csv_columns(const std::string& text, const std::string& source) {
  CsvColumns t;
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line == "\r") continue;
    const std::vector<Field> fields = split(line);
    if (t.names.empty()) {
      for (const Field& f : fields) {
        if (f.text.empty()) fail(source, n, f.col, "empty column name");
        if (t.find(f.text)) fail(source, n, f.col, fmt::format("column '{}' repeats", f.text));
        t.names.push_back(f.text);
        t.columns.emplace_back();
      }
      continue;
    }
    if (fields.size() != t.names.size())
      fail(source, n, 1, fmt::format("{} fields, the header has {}", fields.size(), t.names.size()));
    for (std::size_t i = 0; i < fields.size(); ++i) t.columns[i].push_back(number(fields[i], source, n));
  }
  if (t.names.empty()) fail(source, 1, 1, "empty file: expected a header row");
  return t;
}

CsvColumns read_csv_columns(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot read", path));
  std::ostringstream s;
  s << f.rdbuf();
  return parse_csv_columns(s.str(), path);
}

}  // namespace kanegen::report
