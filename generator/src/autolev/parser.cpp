// Autolev listings: expressions and declarations parsed (see parser.h).
#include "autolev/parser.h"

#include <fmt/format.h>

#include "kanegen/gen/spec.h"

namespace kanegen::gen::autolev {

std::string describe(const Token& t) {
  return t.kind == Token::end ? std::string("the end of the statement") : fmt::format("'{}'", t.text);
}

Parser::Parser(const Statement& s, std::string path, size_t start) : s_(s), path_(std::move(path)), i_(start) {}

const Token& Parser::peek(size_t ahead) const {
  size_t k = i_ + ahead;
  return k < s_.tokens.size() ? s_.tokens[k] : s_.tokens.back();
}

bool Parser::accept(const char* op) {
  if (!at(op)) return false;
  ++i_;
  return true;
}

void Parser::expect(const char* op, const char* after) {
  if (accept(op)) return;
  if (after) fail(fmt::format("expected '{}' after {}, found {}", op, after, describe(peek())));
  fail(fmt::format("expected '{}', found {}", op, describe(peek())));
}

std::string Parser::name(const char* what) {
  if (peek().kind != Token::name) fail(fmt::format("expected {}, found {}", what, describe(peek())));
  return s_.tokens[i_++].text;
}

void Parser::expect_end(const char* after) {
  if (at_end()) return;
  if (after) fail(fmt::format("unexpected {} after {}", describe(peek()), after));
  fail(fmt::format("unexpected {}", describe(peek())));
}

void Parser::fail(const std::string& what) const { fail_at(peek().line, peek().column, what); }

void Parser::fail_at(int line, int column, const std::string& what) const {
  throw ModelError(SourceLoc{path_, line, column}, what);
}

Expr Parser::node(Expr::Kind k, const Token& at, std::vector<Expr> args) const {
  Expr e;
  e.kind = k;
  e.line = at.line;
  e.column = at.column;
  e.args = std::move(args);
  return e;
}

// ---- expressions: sums of products of powers, '^' binding tighter than unary minus -------------
Expr Parser::expression() { return sum(); }

Expr Parser::sum() {
  Expr e = product();
  while (at("+") || at("-")) {
    const Token& op = s_.tokens[i_++];
    Expr rhs = product();
    e = node(op.text == "+" ? Expr::add : Expr::subtract, op, {std::move(e), std::move(rhs)});
  }
  return e;
}

Expr Parser::product() {
  Expr e = unary();
  while (at("*") || at("/")) {
    const Token& op = s_.tokens[i_++];
    Expr rhs = unary();
    e = node(op.text == "*" ? Expr::multiply : Expr::divide, op, {std::move(e), std::move(rhs)});
  }
  return e;
}

Expr Parser::unary() {
  if (at("-")) {
    const Token& op = s_.tokens[i_++];
    return node(Expr::negate, op, {unary()});
  }
  if (accept("+")) return unary();
  return power();
}

Expr Parser::power() {
  Expr base = primary();
  if (at("^")) {
    const Token& op = s_.tokens[i_++];
    Expr exponent = unary();
    return node(Expr::power, op, {std::move(base), std::move(exponent)});
  }
  return base;
}

Expr Parser::primary() {
  const Token& t = peek();
  if (t.kind == Token::number) {
    ++i_;
    if (at(">")) {
      // 0>: the zero vector (text empty); 1>>: the unit dyadic
      Expr e = node(Expr::vector, t);
      while (accept(">")) ++e.arrows;
      if (e.arrows > 1) e.text = t.text;
      return e;
    }
    Expr e = node(Expr::number, t);
    e.text = t.text;
    return e;
  }
  if (t.is("(")) {
    ++i_;
    Expr e = expression();
    expect(")", "the expression in parentheses");
    return e;
  }
  if (t.is("[")) {
    ++i_;
    return matrix(t);
  }
  if (t.kind != Token::name) fail(fmt::format("expected a value, found {}", describe(t)));
  ++i_;
  if (at("(")) {
    ++i_;
    return call(t);
  }
  if (at(">")) {
    Expr e = node(Expr::vector, t);
    e.text = t.text;
    while (accept(">")) ++e.arrows;
    return e;
  }
  if (at("[")) {
    ++i_;
    Expr e = node(Expr::index, t);
    e.text = t.text;
    if (!at("]"))
      do e.args.push_back(argument());
      while (accept(","));
    expect("]", "the subscripts");
    return e;
  }
  Expr e = node(Expr::scalar, t);
  e.text = t.text;
  while (accept("'")) ++e.primes;
  return e;
}

// an argument of a call: an expression, or x = value, or a:b
Expr Parser::argument() {
  auto range = [&]() {
    Expr e = expression();
    if (!at(":")) return e;
    const Token& op = s_.tokens[i_++];
    Expr hi = expression();
    return node(Expr::range, op, {std::move(e), std::move(hi)});
  };
  Expr e = range();
  if (!at("=")) return e;
  const Token& op = s_.tokens[i_++];
  Expr rhs = range();
  return node(Expr::equation, op, {std::move(e), std::move(rhs)});
}

Expr Parser::call(const Token& name) {
  Expr e = node(Expr::call, name);
  e.text = name.text;
  if (!at(")"))
    do e.args.push_back(argument());
    while (accept(","));
  expect(")", fmt::format("the arguments of {}", name.text).c_str());
  return e;
}

// [a, b; c, d]: rows separated by ';'
Expr Parser::matrix(const Token& open) {
  Expr e = node(Expr::matrix, open);
  size_t columns = 0, in_row = 0;
  for (;;) {
    e.args.push_back(expression());
    ++in_row;
    if (accept(",")) continue;
    if (e.rows > 0 && in_row != columns) fail("the rows of a matrix differ in length");
    columns = in_row;
    in_row = 0;
    ++e.rows;
    if (accept(";")) continue;
    expect("]", "the matrix elements");
    return e;
  }
}

// ---- declarations --------------------------------------------------------------------------------
int Parser::whole_number(const char* what) {
  const Token& t = peek();
  if (t.kind != Token::number || t.text.find_first_not_of("0123456789") != std::string::npos || t.text.size() > 6)
    fail(fmt::format("expected a whole number in {}, found {}", what, describe(t)));
  ++i_;
  return std::stoi(t.text);
}

std::vector<DeclaredName> Parser::declared_name(bool values) {
  const Token& t = peek();
  std::string base = name();
  std::vector<std::string> names{base};
  if (accept("{")) {
    // Q{3}: Q1..Q3; Q{2:4}: Q2..Q4; P{1:2, 1:3} and C{2, 3}: P11, P12, .., P23
    std::vector<std::pair<int, int>> ranges;
    do {
      int a = whole_number("a name range"), b = a;
      if (accept(":")) b = whole_number("a name range");
      else a = 1;
      if (b < a || b - a > 1000) fail_at(t.line, t.column, fmt::format("the name range of '{}' is empty or too long", base));
      ranges.push_back({a, b});
    } while (accept(",") && ranges.size() < 2);
    expect("}", "a name range");
    if (ranges.size() == 2 && (ranges[0].second - ranges[0].first + 1) * (ranges[1].second - ranges[1].first + 1) > 10000)
      fail_at(t.line, t.column, fmt::format("the name range of '{}' is too long", base));
    names = {base};
    for (auto [a, b] : ranges) {
      std::vector<std::string> longer;
      for (auto& n : names)
        for (int k = a; k <= b; ++k) longer.push_back(n + std::to_string(k));
      names = longer;
    }
  }
  if (at("+") || at("-")) ++i_;  // CONSTANTS k+ (a positive constant): the sign is not used
  int primes = 0;
  while (accept("'")) ++primes;
  std::optional<Expr> value;
  if (values && accept("=")) value = expression();
  std::vector<DeclaredName> out;
  for (auto& n : names) out.push_back({n, primes, value, t.line, t.column});
  return out;
}

std::vector<DeclaredName> Parser::declared_names(bool values) {
  std::vector<DeclaredName> out;
  if (at_end()) fail("expected a name");
  for (;;) {
    auto more = declared_name(values);
    out.insert(out.end(), more.begin(), more.end());
    if (!accept(",")) break;
  }
  return out;
}

}  // namespace kanegen::gen::autolev
