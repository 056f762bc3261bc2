// A recursive-descent reader of GiNaC's expression grammar that stops at the first fault:
//   sum := product (('+' | '-') product)*      product := unary (('*' | '/') unary)*
//   unary := ('+' | '-') unary | power         power := primary ('^' unary)?
//   primary := number | name ['(' [sum (',' sum)*] ')'] | '(' sum ')'
// GiNaC's own parse errors carry no usable column; this gives one.
#include "expression_syntax.h"

#include <cctype>

#include <fmt/format.h>

namespace kanegen::gen {
namespace {

struct Fault {
  SyntaxFault fault;
};

class Reader {
 public:
  explicit Reader(const std::string& text) : s_(text) {}

  void read() {
    sum();
    skip_space();
    if (pos_ < s_.size()) {
      char c = s_[pos_];
      if (c == ')') fail(pos_, "')' has no matching '('");
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '(')
        fail(pos_, fmt::format("unexpected character '{}'", c));
      fail(pos_, fmt::format("expected an operator before {}", token_at(pos_)));
    }
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) { throw Fault{SyntaxFault{at, what}}; }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool take(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  std::string token_at(std::size_t at) const {
    std::size_t end = at;
    auto word = [&](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
    while (end < s_.size() && word(s_[end])) ++end;
    if (end == at) end = at + 1;
    return "'" + s_.substr(at, end - at) + "'";
  }
  void sum() {
    product();
    while (take('+') || take('-')) product();
  }
  void product() {
    unary();
    while (take('*') || take('/')) unary();
  }
  void unary() {
    if (take('-') || take('+')) return unary();
    primary();
    if (take('^')) unary();
  }
  void primary() {
    skip_space();
    if (pos_ >= s_.size()) fail(s_.size(), "the expression ends where a number, name or '(' is expected");
    char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    if (c == '(') {
      std::size_t open = pos_++;
      sum();
      if (!take(')')) close_fault(open);
      return;
    }
    if (c == '*' && pos_ > 0 && s_[pos_ - 1] == '*') fail(pos_, "unexpected '*' (a power is written '^')");
    if (c == ')' || c == '+' || c == '*' || c == '/' || c == '^' || c == ',')
      fail(pos_, fmt::format("expected a number, name or '(' before '{}'", c));
    fail(pos_, fmt::format("unexpected character '{}'", c));
  }
  void close_fault(std::size_t open) {
    skip_space();
    if (pos_ >= s_.size()) fail(open, "this '(' is not closed");
    fail(pos_, fmt::format("expected ')' or an operator before {}", token_at(pos_)));
  }
  void number() {
    std::size_t start = pos_;
    while (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.')) ++pos_;
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      std::size_t e = pos_ + 1;
      if (e < s_.size() && (s_[e] == '+' || s_[e] == '-')) ++e;
      if (e < s_.size() && std::isdigit(static_cast<unsigned char>(s_[e]))) {
        pos_ = e;
        while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      }
    }
    std::string text = s_.substr(start, pos_ - start);
    if (text.find('.') != text.rfind('.')) fail(start, fmt::format("'{}' is not a number", text));
  }
  void name() {
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    if (!take('(')) return;
    std::size_t open = pos_ - 1;
    if (take(')')) return;
    do sum();
    while (take(','));
    if (!take(')')) close_fault(open);
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<SyntaxFault> find_syntax_fault(const std::string& text) {
  try {
    Reader(text).read();
  } catch (const Fault& f) {
    return f.fault;
  }
  return std::nullopt;
}

std::size_t find_name(const std::string& text, const std::string& name) {
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    bool starts = at == 0 || !word(text[at - 1]);
    bool ends = at + name.size() >= text.size() || !word(text[at + name.size()]);
    if (starts && ends) return at;
  }
  return std::string::npos;
}

}  // namespace kanegen::gen
