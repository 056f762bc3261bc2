// Forward-mode evaluation (generator/src/dual.cpp): values and derivatives of the functions the
// model format allows against their closed forms, through an intermediate, at 40 digits.
#include <cmath>

#include <gtest/gtest.h>

#include "dual.h"

namespace kanegen::gen {
namespace {

using GiNaC::ex;

struct Precision40 {
  Precision40() : saved(GiNaC::Digits) { GiNaC::Digits = 40; }
  ~Precision40() { GiNaC::Digits = saved; }
  long saved;
};

TEST(Dual, FunctionsAndTheirDerivatives) {
  Precision40 digits;
  GiNaC::realsymbol x("x"), y("y"), z("z0");
  Equations eq;
  eq.intermediates.push_back({z, GiNaC::sin(x) * y});  // z = y sin x
  const double X = 0.7, Y = -1.3;
  DualEvaluator f(eq, {{x, working_number(X)}, {y, working_number(Y)}}, {x, y});
  struct Case {
    ex e;
    double value, dx, dy;
  };
  const double Z = Y * std::sin(X);
  const Case cases[] = {
      {z * z, Z * Z, 2 * Z * Y * std::cos(X), 2 * Z * std::sin(X)},
      {GiNaC::atan2(y, x), std::atan2(Y, X), -Y / (X * X + Y * Y), X / (X * X + Y * Y)},
      {GiNaC::sqrt(x * x + y * y), std::hypot(X, Y), X / std::hypot(X, Y), Y / std::hypot(X, Y)},
      {GiNaC::exp(x) * GiNaC::cos(y), std::exp(X) * std::cos(Y), std::exp(X) * std::cos(Y), -std::exp(X) * std::sin(Y)},
      {GiNaC::pow(x, y), std::pow(X, Y), Y * std::pow(X, Y - 1), std::pow(X, Y) * std::log(X)},
      {GiNaC::tanh(x) + GiNaC::asin(x / 2) + GiNaC::abs(y), std::tanh(X) + std::asin(X / 2) + std::fabs(Y),
       1 - std::tanh(X) * std::tanh(X) + 0.5 / std::sqrt(1 - X * X / 4), -1},
      {GiNaC::Pi * x, M_PI * X, M_PI, 0},
  };
  for (const Case& c : cases) {
    Dual d = f(c.e);
    EXPECT_NEAR(d.v.to_double(), c.value, 1e-14) << c.e;
    EXPECT_NEAR(d.d[0].to_double(), c.dx, 1e-14) << c.e;
    EXPECT_NEAR(d.d[1].to_double(), c.dy, 1e-14) << c.e;
  }
  EXPECT_THROW(f(GiNaC::realsymbol("unknown")), std::runtime_error);
}

// a double is taken exactly, then carried at the working precision: the binary values of 0.1,
// 0.2 and 0.3 differ by exactly 2^-55 (in double arithmetic the difference rounds to 2^-54)
TEST(Dual, WorkingNumbersAreTheDoublesExactly) {
  Precision40 digits;
  GiNaC::numeric d = working_number(0.1) + working_number(0.2) - working_number(0.3);
  EXPECT_DOUBLE_EQ(d.to_double(), std::ldexp(1.0, -55));
  EXPECT_LT(GiNaC::abs(d - GiNaC::numeric(1, 36028797018963968L)).to_double(), 1e-50);  // 2^55
}

}  // namespace
}  // namespace kanegen::gen
