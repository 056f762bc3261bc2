// Autolev listings: statements and their tokens, each with its line and column.
//
// A statement is one line, or several joined by a trailing '&'; '%' starts a comment; a trailing
// ';' (it only suppresses Autolev's display) is dropped.
#pragma once

#include <string>
#include <vector>

namespace kanegen::gen::autolev {

struct Token {
  enum Kind { name, number, op, end } kind = end;
  std::string text;
  int line = 0, column = 0;
  bool is(const char* o) const { return kind == op && text == o; }
};

struct Statement {
  std::vector<Token> tokens;  // the last one is `end`, placed just after the statement
  std::string text;           // as written, continuation lines joined
  int line = 0, column = 0;   // where the statement starts
};

// the statements of a listing; throws ModelError ("path:line:col: ...") on a character Autolev
// does not have
std::vector<Statement> read_statements(const std::string& text, const std::string& path);

std::string lower(std::string s);

}  // namespace kanegen::gen::autolev
