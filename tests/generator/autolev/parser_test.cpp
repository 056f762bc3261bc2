// Autolev parser: expression trees (precedence, vectors, calls, matrices), declared names and
// the locations of syntax errors.
#include <gtest/gtest.h>

#include "autolev/parser.h"
#include "located_error.h"

namespace kanegen::gen::autolev {
namespace {

// a tree in prefix form: (+ a (* b c))
std::string show(const Expr& e) {
  static const char* ops[] = {"", "", "", "", "neg", "+", "-", "*", "/", "^", "matrix", "", "=", ":"};
  switch (e.kind) {
    case Expr::number:
      return e.text;
    case Expr::scalar:
      return e.text + std::string(e.primes, '\'');
    case Expr::vector:
      return (e.text.empty() ? "0" : e.text) + std::string(e.arrows ? e.arrows : 1, '>');
    default:
      break;
  }
  std::string s = "(" + (e.kind == Expr::call || e.kind == Expr::index ? e.text : std::string(ops[e.kind]));
  if (e.kind == Expr::matrix) s += std::to_string(e.rows);
  for (const Expr& a : e.args) s += " " + show(a);
  return s + ")";
}

std::string parsed(const std::string& text) {
  auto st = read_statements(text, "p.al");
  Parser p(st.at(0), "p.al");
  Expr e = p.expression();
  p.expect_end();
  return show(e);
}

TEST(AutolevParser, Precedence) {
  EXPECT_EQ(parsed("a + b*c - d/e"), "(- (+ a (* b c)) (/ d e))");
  EXPECT_EQ(parsed("-a^2"), "(neg (^ a 2))");
  EXPECT_EQ(parsed("a^-b"), "(^ a (neg b))");
  EXPECT_EQ(parsed("(a + b)*c"), "(* (+ a b) c)");
  EXPECT_EQ(parsed("q1'' + x'"), "(+ q1'' x')");
}

TEST(AutolevParser, VectorsCallsAndMatrices) {
  EXPECT_EQ(parsed("l/2*a2> + P_NO_AO> - 0>"), "(- (+ (* (/ l 2) a2>) P_NO_AO>) 0>)");
  EXPECT_EQ(parsed("1>>"), "1>>");
  EXPECT_EQ(parsed("Vector(Ground, q1, q2, 0)"), "(Vector Ground q1 q2 0)");
  EXPECT_EQ(parsed("KE()"), "(KE)");
  EXPECT_EQ(parsed("Evaluate(E, x = 1, y = 0:2)"), "(Evaluate E (= x 1) (= y (: 0 2)))");
  EXPECT_EQ(parsed("[a, b; c, d]"), "(matrix2 a b c d)");
  EXPECT_EQ(parsed("A[1, 2]"), "(A 1 2)");
}

TEST(AutolevParser, DeclaredNames) {
  auto st = read_statements("Constants g = 9.81, q{2:3}', P{1:2, 1:2}, C{2}, k+\n", "p.al");
  Parser p(st[0], "p.al", 1);
  auto names = p.declared_names();
  std::vector<std::string> got;
  for (auto& d : names) got.push_back(d.name + std::string(d.primes, '\'') + (d.value ? "=" + show(*d.value) : ""));
  EXPECT_EQ(got, (std::vector<std::string>{"g=9.81", "q2'", "q3'", "P11", "P12", "P21", "P22", "C1", "C2", "k"}));
  EXPECT_EQ(names[1].column, 21);
}

void expect_error(const std::string& text, const std::string& where, const std::string& what) {
  testing::expect_located_error([&] { parsed(text); }, where, what);
}

TEST(AutolevParser, SyntaxErrorsAreLocated) {
  // Gravity(-g*N2> without its ')': the error is at the end of the statement
  expect_error("Gravity(-g*N2>", "p.al:1:15", "expected ')' after the arguments of Gravity, found the end of the statement");
  expect_error("a + * b", "p.al:1:5", "expected a value, found '*'");
  expect_error("[1, 2; 3]", "p.al:1:9", "the rows of a matrix differ in length");
  expect_error("sin(x) cos(y)", "p.al:1:8", "unexpected 'cos'");
  expect_error("x +\n", "p.al:1:4", "expected a value, found the end of the statement");
}

}  // namespace
}  // namespace kanegen::gen::autolev
