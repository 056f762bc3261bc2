// Autolev expressions: undefined names, and what cannot be formed, each located where it is
// written.
#include <gtest/gtest.h>

#include "read_listing.h"

namespace kanegen::gen::autolev {
namespace {

TEST(AutolevExpressions, UndefinedNamesAreErrors) {
  expect_error("newtonian n\nconstants g\ngravity(-gg*n2>)\n", "s.al:3:10", "'gg' is not declared");
  expect_error(kPendulum + "p_no_ao> = l*b1>\n", "s.al:7:14", "'b1>' is not a known vector");
  expect_error(kPendulum + "x = dot(p_no_zz>, n1>)\n", "s.al:7:9", "its two points are not declared");
  expect_error("newtonian n\nmass a = 3\n", "s.al:2:6", "'a' is not a body or particle");
}

TEST(AutolevExpressions, WhatCannotBeFormedIsAnErrorWhereItIs) {
  expect_error("constants a\nx = a/0\n", "s.al:2:6", "division by zero");
  expect_error("newtonian n\nframes b\nx = dot(b1>, n1>)\n", "s.al:3:5", "frame 'b' has no orientation");
  expect_error("newtonian n\nnewtonian m\n", "s.al:2:11", "a second NEWTONIAN");
  expect_error("constants a\nx = a + n1>\n", "s.al:2:9", "'n1>' is not a known vector");
  expect_error("newtonian n\nx = 2 + n1>\n", "s.al:2:7", "adding a scalar and a vector");
  expect_error("constants a\nx = sin(a, a)\n", "s.al:2:5", "sin() takes 1 argument, found 2");
  expect_error("constants a\nx = taylor(a, 1)\n", "s.al:2:5", "function 'taylor' is not supported");
  expect_error("newtonian n\nbodies a\nw_a_n>> = 0>\n", "s.al:3:1", "dyadics are not supported");
}

}  // namespace
}  // namespace kanegen::gen::autolev
