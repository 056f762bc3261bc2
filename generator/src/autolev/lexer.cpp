// Autolev listings: statements and tokens (see lexer.h).
#include "autolev/lexer.h"

#include <cctype>
#include <sstream>

#include <fmt/format.h>

#include "kanegen/gen/spec.h"

namespace kanegen::gen::autolev {
namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool starts_name(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool in_name(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string shown(char c) {
  if (std::isprint(static_cast<unsigned char>(c))) return fmt::format("'{}'", c);
  return fmt::format("byte 0x{:02x}", static_cast<unsigned>(static_cast<unsigned char>(c)));
}

// the end of a number starting at i: digits, a decimal point, an exponent
size_t number_end(const std::string& s, size_t i) {
  size_t j = i;
  while (j < s.size() && (is_digit(s[j]) || s[j] == '.')) ++j;
  if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
    size_t k = j + 1;
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    if (k < s.size() && is_digit(s[k])) {
      j = k;
      while (j < s.size() && is_digit(s[j])) ++j;
    }
  }
  return j;
}

// the tokens of one physical line (comment already removed)
void tokenize_line(const std::string& s, int line, const std::string& path, std::vector<Token>& out) {
  static const std::string single = "+-*/^(),='>[]{}:;.";
  size_t i = 0;
  while (i < s.size()) {
    char c = s[i];
    int column = static_cast<int>(i) + 1;
    if (is_space(c)) {
      ++i;
    } else if (starts_name(c)) {
      size_t j = i;
      while (j < s.size() && in_name(s[j])) ++j;
      out.push_back({Token::name, s.substr(i, j - i), line, column});
      i = j;
    } else if (is_digit(c) || (c == '.' && i + 1 < s.size() && is_digit(s[i + 1]))) {
      size_t j = number_end(s, i);
      out.push_back({Token::number, s.substr(i, j - i), line, column});
      i = j;
    } else if (std::string(":+-*/").find(c) != std::string::npos && i + 1 < s.size() && s[i + 1] == '=') {
      out.push_back({Token::op, s.substr(i, 2), line, column});  // := += -= *= /=
      i += 2;
    } else if (single.find(c) != std::string::npos) {
      out.push_back({Token::op, std::string(1, c), line, column});
      ++i;
    } else {
      throw ModelError(SourceLoc{path, line, column}, fmt::format("unexpected character {}", shown(c)));
    }
  }
}

std::string trimmed(const std::string& s) {
  size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<Statement> read_statements(const std::string& text, const std::string& path) {
  std::vector<Statement> out;
  std::istringstream in(text);
  std::string raw;
  Statement cur;
  int n = 0;
  auto close = [&](int line, int column) {
    while (!cur.tokens.empty() && cur.tokens.back().is(";")) cur.tokens.pop_back();
    if (!cur.tokens.empty()) {
      cur.line = cur.tokens.front().line;
      cur.column = cur.tokens.front().column;
      cur.text = trimmed(cur.text);
      cur.tokens.push_back({Token::end, "", line, column});
      out.push_back(std::move(cur));
    }
    cur = Statement{};
  };
  while (std::getline(in, raw)) {
    ++n;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    std::string s = raw.substr(0, raw.find('%'));
    while (!s.empty() && is_space(s.back())) s.pop_back();
    bool continued = !s.empty() && s.back() == '&';
    if (continued) s.back() = ' ';
    tokenize_line(s, n, path, cur.tokens);
    cur.text += (cur.text.empty() ? "" : " ") + trimmed(s);
    if (!continued) close(n, static_cast<int>(s.size()) + 1);
  }
  close(n, 1);
  return out;
}

}  // namespace kanegen::gen::autolev
