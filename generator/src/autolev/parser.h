// Autolev listings: expressions as syntax trees, and the pieces statements are made of
// (name lists with ranges, primes and values). No meaning is attached here.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autolev/lexer.h"

namespace kanegen::gen::autolev {

struct Expr {
  enum Kind {
    number,       // text: the literal
    scalar,       // text: the name, primes: its primes
    vector,       // text: the name before '>' (arrows: 1 vector, 2 dyadic)
    call,         // text: the function, args: its arguments
    negate,       // args[0]
    add,          // args[0] + args[1]
    subtract,
    multiply,
    divide,
    power,
    matrix,       // args: the elements row by row, rows: their number
    index,        // text: the name, args: the subscripts
    equation,     // args[0] = args[1] (inside a call: EVALUATE(E, x=1))
    range         // args[0] : args[1]
  };
  Kind kind = number;
  std::string text;
  int primes = 0, arrows = 0, rows = 0;
  std::vector<Expr> args;
  int line = 0, column = 0;
};

// a name in a declaration: Q{1:3}', g = 9.81, MA = 10 (in MASS A = MA = 10)
struct DeclaredName {
  std::string name;
  int primes = 0;
  std::optional<Expr> value;
  int line = 0, column = 0;
};

class Parser {
 public:
  Parser(const Statement& s, std::string path, size_t start = 0);

  Expr expression();
  // names separated by commas, to the end of the statement (or a closing ']' when inside)
  std::vector<DeclaredName> declared_names(bool values = true);
  // one declared name (with its range expanded into several)
  std::vector<DeclaredName> declared_name(bool values = true);

  const Token& peek(size_t ahead = 0) const;
  bool at(const char* op) const { return peek().is(op); }
  bool at_end() const { return peek().kind == Token::end; }
  bool accept(const char* op);
  void skip() { if (!at_end()) ++i_; }
  void expect(const char* op, const char* after = nullptr);
  std::string name(const char* what = "a name");
  void expect_end(const char* after = nullptr);
  size_t position() const { return i_; }

  [[noreturn]] void fail(const std::string& what) const;  // at the next token
  [[noreturn]] void fail_at(int line, int column, const std::string& what) const;

 private:
  Expr sum();
  Expr product();
  Expr unary();
  Expr power();
  Expr primary();
  Expr call(const Token& name);
  Expr matrix(const Token& open);
  Expr argument();
  Expr node(Expr::Kind k, const Token& at, std::vector<Expr> args = {}) const;
  int whole_number(const char* what);

  const Statement& s_;
  std::string path_;
  size_t i_;
};

// "'x'" for a token, "the end of the statement" for the end
std::string describe(const Token& t);

}  // namespace kanegen::gen::autolev
