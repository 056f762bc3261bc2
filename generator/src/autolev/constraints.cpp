// Autolev listings: constraints. DEPENDENT[i] = f (a velocity constraint f = 0, linear in the
// speeds) and CONSTRAIN(DEPENDENT[u, ...]) (the dependent speeds) become motion constraints;
// CONFIG[i] = f (a configuration constraint, whose rate the DEPENDENT rows hold) becomes the
// variable CONFIG_i, an output to watch; ZEE_NOT changes only Autolev's code output.
#include <fmt/format.h>

#include "autolev/semantics.h"

namespace kanegen::gen::autolev {

bool StatementReader::constraint_statement(const std::string& head, const Statement& s, size_t eq) {
  if (head == "zee_not") {
    l_.note(l_.here, fmt::format("'{}' has no effect on the imported model (which quantities Autolev's code leaves "
                                 "unexpanded)", s.text));
    return true;
  }
  if (head == "constrain") {
    constrain(s);
    return true;
  }
  if ((head == "dependent" || head == "config") && eq > 0) {
    indexed_assignment(head, s, eq);
    return true;
  }
  return false;
}

// DEPENDENT[i] = f, CONFIG[i] = f: the named variable DEPENDENT_i (CONFIG_i)
void StatementReader::indexed_assignment(const std::string& head, const Statement& s, size_t eq) {
  const Token& first = s.tokens[0];
  if (eq != 4 || !s.tokens[1].is("[") || s.tokens[2].kind != Token::number || !s.tokens[3].is("]") ||
      s.tokens[eq].text != "=")
    l_.error(at(first), fmt::format("expected {}[i] = expression", first.text));
  Parser rhs_p(s, l_.path, eq + 1);
  if (rhs_p.at_end()) rhs_p.fail("expected a value after '='");
  Expr rhs = rhs_p.expression();
  rhs_p.expect_end("the expression");
  Token name = first;
  name.text = fmt::format("{}_{}", head == "dependent" ? "DEPENDENT" : "CONFIG", s.tokens[2].text);
  scalar_assignment(name, 0, "=", rhs);
  if (head == "dependent") {
    l_.dependent_rows.push_back({lower(name.text), at(first)});
  } else {
    l_.outputs.push_back({name.text, at(first)});
    l_.note(at(first), fmt::format("{}: a configuration constraint, the output {} (the DEPENDENT rows hold its rate)",
                                   first.text, name.text));
  }
}

// CONSTRAIN(DEPENDENT[q1', u2, ...])
void StatementReader::constrain(const Statement& s) {
  const auto& t = s.tokens;
  size_t k = 1;
  auto expect = [&](const char* what) {
    if (k >= t.size() || !t[k].is(what)) l_.error(at(t[std::min(k, t.size() - 1)]), "expected CONSTRAIN(DEPENDENT[speeds])");
    ++k;
  };
  expect("(");
  if (k >= t.size() || lower(t[k].text) != "dependent") l_.error(at(t[0]), "expected CONSTRAIN(DEPENDENT[speeds])");
  ++k;
  expect("[");
  while (k < t.size() && !t[k].is("]")) {
    if (t[k].is(",")) {
      ++k;
      continue;
    }
    if (t[k].kind != Token::name) l_.error(at(t[k]), "CONSTRAIN: expected the name of a speed");
    std::string key = lower(t[k].text);
    Where w = at(t[k]);
    ++k;
    while (k < t.size() && t[k].is("'")) key += "'", ++k;
    l_.dependent_speeds.push_back({key, w});
  }
  expect("]");
  expect(")");
  l_.constrain_at = at(t[0]);
}

}  // namespace kanegen::gen::autolev
