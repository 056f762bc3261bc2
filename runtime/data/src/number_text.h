// Numbers as text for the recording files: shortest round-trip decimal out, exact parse in.
// Internal to kanegen_data.
#ifndef KANEGEN_DATA_NUMBER_TEXT_H
#define KANEGEN_DATA_NUMBER_TEXT_H

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

namespace kanegen::data::number_text {

// shortest decimal that reads back to x (fmt's round-trip format); "nan", "inf", "-inf"
inline std::string format(double x) {
  if (std::isnan(x)) return "nan";
  return fmt::format("{}", x);
}

// as format(), with ".0" added to an integer so that TOML reads a float
inline std::string format_toml_float(double x) {
  std::string s = format(x);
  if (s.find_first_of(".eEn") == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}

// the whole of `text` as a double (decimal, "nan", "inf", "-inf"); false if it is not one
inline bool parse(const std::string& text, double& x) {
  if (text == "nan" || text == "-nan" || text == "NaN") {
    x = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* begin = text.data();
  if (!text.empty() && text[0] == '+') ++begin;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(begin, end, x);
  return begin != end && r.ec == std::errc() && r.ptr == end;
}

}  // namespace kanegen::data::number_text

#endif
