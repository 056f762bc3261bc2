// Autolev lexer: statements, continuations, comments, trailing ';' and token locations.
#include <gtest/gtest.h>

#include "autolev/lexer.h"
#include "located_error.h"

namespace kanegen::gen::autolev {
namespace {

std::vector<std::string> texts(const Statement& s) {
  std::vector<std::string> out;
  for (const Token& t : s.tokens)
    if (t.kind != Token::end) out.push_back(t.text);
  return out;
}

TEST(AutolevLexer, StatementsCommentsAndContinuations) {
  auto st = read_statements("% a comment\n\nConstants g = 9.81  % gravity\nZero = a + &\n   b\r\n", "t.al");
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(st[0].line, 3);
  EXPECT_EQ(texts(st[0]), (std::vector<std::string>{"Constants", "g", "=", "9.81"}));
  EXPECT_EQ(st[1].line, 4);
  EXPECT_EQ(st[1].text, "Zero = a + b");
  // a continued statement's tokens keep their own lines and columns
  EXPECT_EQ(st[1].tokens[4].text, "b");
  EXPECT_EQ(st[1].tokens[4].line, 5);
  EXPECT_EQ(st[1].tokens[4].column, 4);
  EXPECT_EQ(st[1].tokens.back().kind, Token::end);
}

TEST(AutolevLexer, TrailingSemicolonIsDropped) {
  auto st = read_statements("Simprot(N, A, 3, q);\nM = [1; 2];\n", "t.al");
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(texts(st[0]).back(), ")");
  // inside a matrix ';' separates rows and stays
  EXPECT_EQ(texts(st[1]), (std::vector<std::string>{"M", "=", "[", "1", ";", "2", "]"}));
}

TEST(AutolevLexer, NumbersNamesAndCompoundOperators) {
  auto st = read_statements("x := 1.0E-07*.5e2 + q{1:3}'' - P_NO_AO> += 30deg\n", "t.al");
  EXPECT_EQ(texts(st[0]), (std::vector<std::string>{"x", ":=", "1.0E-07", "*", ".5e2", "+", "q", "{", "1", ":", "3",
                                                     "}", "'", "'", "-", "P_NO_AO", ">", "+=", "30", "deg"}));
  EXPECT_EQ(st[0].tokens[2].kind, Token::number);
  EXPECT_EQ(st[0].tokens[15].kind, Token::name);
}

TEST(AutolevLexer, AnUnknownCharacterIsAnErrorAtItsColumn) {
  testing::expect_located_error([] { read_statements("newtonian n\ny#1# = 3\n", "m.al"); }, "m.al:2:2", "'#'");
  testing::expect_located_error([] { read_statements(std::string("a = \x01"), "m.al"); }, "m.al:1:5", "byte 0x01");
}

}  // namespace
}  // namespace kanegen::gen::autolev
