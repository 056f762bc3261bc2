// The expression fault locator: offsets and messages, and sound text left alone.
#include <gtest/gtest.h>

#include "expression_syntax.h"

namespace kanegen::gen {
namespace {

TEST(ExpressionSyntax, SoundTextHasNoFault) {
  for (const char* ok : {"1", "-x", "+-x", "a*b/c - d^-2", "sin(q1)*cos(q2, 3)", "f()", "1.5e-3*k", ".5", "2E+4",
                         "((a))", "  a  +  b  ", "-(a+b)^2", "atan2(y, x)"})
    EXPECT_FALSE(find_syntax_fault(ok)) << ok;
}

TEST(ExpressionSyntax, FaultsAtTheirOffset) {
  struct Case {
    const char* text;
    std::size_t offset;
    const char* what;
  };
  for (const Case& c : {Case{"a*(2+", 5, "the expression ends where a number, name or '(' is expected"},
                        Case{"a*(2+3", 2, "this '(' is not closed"},
                        Case{"a**2", 2, "unexpected '*' (a power is written '^')"},
                        Case{"a $ 2", 2, "unexpected character '$'"},
                        Case{"a b", 2, "expected an operator before 'b'"},
                        Case{"a)", 1, "')' has no matching '('"},
                        Case{"f(a,)", 4, "expected a number, name or '(' before ')'"},
                        Case{"f(a b)", 4, "expected ')' or an operator before 'b'"},
                        Case{"1.2.3", 0, "'1.2.3' is not a number"},
                        Case{"", 0, "the expression ends where a number, name or '(' is expected"}}) {
    auto f = find_syntax_fault(c.text);
    ASSERT_TRUE(f) << c.text;
    EXPECT_EQ(f->offset, c.offset) << c.text;
    EXPECT_EQ(f->what, c.what) << c.text;
  }
}

TEST(ExpressionSyntax, FindNameMatchesWholeWords) {
  EXPECT_EQ(find_name("kk + k*k2", "k"), 5u);
  EXPECT_EQ(find_name("k_1+k", "k"), 4u);
  EXPECT_EQ(find_name("abc", "b"), std::string::npos);
}

}  // namespace
}  // namespace kanegen::gen
