#include "kanegen/report/json_file.h"

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace kanegen::report {

Json read_json_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot read", path));
  std::ostringstream s;
  s << f.rdbuf();
  const std::string text = s.str();
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // the line and column of the byte the parser stopped at
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    std::string what = e.what();
    const std::size_t colon = what.find("error: ");
    if (colon != std::string::npos) what = what.substr(colon + 7);
    throw std::runtime_error(fmt::format("{}:{}:{}: {}", path, line, col, what));
  }
}

double number_at(const Json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace kanegen::report
